// Summed-area table build on the device (shaders/texture/sat_*.comp).
#include "texture/sat_builder.h"

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "sat_types.h"
#include "texture/sat_reference.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/image_readback.h"
#include "vk/pipeline_cache.h"
#include "vk/shader_library.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

constexpr VkBufferUsageFlags kAddressable =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;

uint32_t encodingId(SatEncoding encoding) { return uint32_t(encoding); }  // SAT_ENCODING_*
uint32_t sourceId(SatSource source) { return uint32_t(source); }          // SAT_SOURCE_*

std::string sourceName(SatSource source) {
  switch (source) {
    case SatSource::Unorm8: return "8-bit codes";
    case SatSource::Srgb8: return "sRGB decoded to linear16";
    case SatSource::Unorm16: return "16-bit codes";
    case SatSource::Float: return "float values";
  }
  return "?";
}

uint32_t stripCount(uint32_t width) { return (width + SAT_STRIP_WIDTH - 1) / SAT_STRIP_WIDTH; }

// Whether every box sum of a width x height image of `source` fits in 32 bits.
bool fitsU32(SatSource source, uint32_t width, uint32_t height) {
  return double(satMaxStoredValue(source)) * double(width) * double(height) < 4294967296.0;
}

void splitAddress(VkDeviceAddress address, uint32_t& low, uint32_t& high) {
  low = static_cast<uint32_t>(address);
  high = static_cast<uint32_t>(address >> 32);
}

}  // namespace

std::string satEncodingName(SatEncoding encoding) {
  switch (encoding) {
    case SatEncoding::U32: return "u32";
    case SatEncoding::U64: return "u64";
    case SatEncoding::F32: return "f32 naive";
    case SatEncoding::F32Offset: return "f32 offset";
    case SatEncoding::F64Offset: return "f64 offset";
  }
  return "?";
}

std::optional<SatEncoding> parseSatEncoding(const std::string& name) {
  if (name == "u32") return SatEncoding::U32;
  if (name == "u64") return SatEncoding::U64;
  if (name == "f32") return SatEncoding::F32;
  if (name == "f32-offset") return SatEncoding::F32Offset;
  if (name == "f64-offset") return SatEncoding::F64Offset;
  return std::nullopt;
}

SatSource satSourceFor(TexelFormat format, ColorSpace color_space) {
  switch (format) {
    case TexelFormat::Rgba8: return color_space == ColorSpace::Srgb ? SatSource::Srgb8 : SatSource::Unorm8;
    case TexelFormat::Rgba16: return SatSource::Unorm16;  // sampled as UNORM in either colour space
    case TexelFormat::Rgba16F:
    case TexelFormat::Rgba32F: return SatSource::Float;
  }
  return SatSource::Float;
}

bool satSourceIsInteger(SatSource source) { return source != SatSource::Float; }

uint32_t satMaxStoredValue(SatSource source) {
  switch (source) {
    case SatSource::Unorm8: return 255;
    case SatSource::Srgb8:
    case SatSource::Unorm16: return 65535;
    case SatSource::Float: return 0;
  }
  return 0;
}

bool satEncodingIsInteger(SatEncoding encoding) { return encoding == SatEncoding::U32 || encoding == SatEncoding::U64; }

uint32_t satEntryBytes(SatEncoding encoding) {
  return (encoding == SatEncoding::U64 || encoding == SatEncoding::F64Offset) ? 32 : 16;
}

SatEncoding defaultSatEncoding(SatSource source, uint32_t width, uint32_t height) {
  if (!satSourceIsInteger(source)) return SatEncoding::F64Offset;
  return fitsU32(source, width, height) ? SatEncoding::U32 : SatEncoding::U64;
}

uint64_t satTableBytes(uint32_t width, uint32_t height, SatEncoding encoding) {
  return SAT_HEADER_WORDS * 16ull + (uint64_t(width) + 1) * (uint64_t(height) + 1) * satEntryBytes(encoding);
}

SatPipelines::SatPipelines(const Device& device, ShaderLibrary& shaders) : device_(device), shaders_(shaders) {
  if (!device.capabilities().fp64Tables())
    throw DeviceError(device.name() + " lacks " + device.capabilities().fp64TablesLack() +
                      ", which summed-area tables need; pick a device that has them with --device ('texfilter "
                      "devices' lists them)");
  srgb_table_ = Buffer(device, 256 * sizeof(uint32_t), kAddressable, true, "summed-area table sRGB to linear16 table");
  std::memcpy(srgb_table_.mapped(), srgbLinear16Table().data(), 256 * sizeof(uint32_t));
}

const Pipeline& SatPipelines::get(const std::string& shader, SatEncoding encoding, SatSource source) {
  // Passes that do not depend on (all of) the variant share one pipeline.
  if (shader == "texture/sat_query.comp") {
    encoding = SatEncoding::U32;
    source = SatSource::Unorm8;
  }
  // Pass 1 differs between encodings only in the naive baseline's fp32 rounding.
  if (shader == "texture/sat_rows.comp" && encoding != SatEncoding::F32) encoding = SatEncoding::U32;
  std::vector<SpecConstant> spec = {{SPEC_SAT_ENCODING, encodingId(encoding)}, {SPEC_SAT_SOURCE, sourceId(source)}};
  return device_.pipelines().compute(shaders_, shader, spec);
}

SatTable createSatTable(const Device& device, uint32_t width, uint32_t height, SatSource source, SatEncoding encoding) {
  if (width == 0 || height == 0) throw InputError("summed-area table: the texture has no texels");
  if (satEncodingIsInteger(encoding) && !satSourceIsInteger(source))
    throw InputError("summed-area table: encoding " + satEncodingName(encoding) + " cannot hold " + sourceName(source) +
                     "; use f32, f32-offset or f64-offset");
  if (encoding == SatEncoding::U32 && !fitsU32(source, width, height))
    throw InputError("summed-area table: encoding u32 cannot hold every box sum of a " + std::to_string(width) + "x" +
                     std::to_string(height) + " texture of " + sourceName(source) + " (the image sum may pass 2^32); " +
                     "use u64");
  const uint64_t bytes = satTableBytes(width, height, encoding);
  const uint64_t limit = device.maxAllocationSize();
  if (bytes > limit)
    throw InputError("summed-area table: a " + std::to_string(width) + "x" + std::to_string(height) + " " +
                     satEncodingName(encoding) + " table needs " + std::to_string(bytes) + " bytes, more than " +
                     device.name() + " can allocate at once (" + std::to_string(limit) + ")");
  SatTable table;
  table.width = width;
  table.height = height;
  table.encoding = encoding;
  table.source = source;
  table.range = satValueRange(source);
  table.buffer = Buffer(
      device, bytes, kAddressable | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, false,
      "summed-area table " + std::to_string(width) + "x" + std::to_string(height) + " " + satEncodingName(encoding));
  return table;
}

SatScratch createSatScratch(const Device& device, const SatTable& table) {
  SatScratch scratch;
  scratch.strip_sums = Buffer(device, uint64_t(stripCount(table.width)) * table.height * 32, kAddressable, false,
                              "summed-area table strip sums");
  scratch.row_totals = Buffer(device, uint64_t(table.height) * 32, kAddressable, false, "summed-area table row totals");
  return scratch;
}

namespace {

gpu::SatBuildPush buildPush(SatPipelines& pipelines, const SatTable& table, const SatScratch* scratch) {
  gpu::SatBuildPush push{};
  push.size = {table.width, table.height, stripCount(table.width), 0};
  splitAddress(table.address(), push.table.x, push.table.y);
  if (scratch) {
    splitAddress(scratch->strip_sums.deviceAddress(), push.table.z, push.table.w);
    splitAddress(scratch->row_totals.deviceAddress(), push.totals.x, push.totals.y);
  }
  splitAddress(pipelines.srgbTableAddress(), push.totals.z, push.totals.w);
  return push;
}

void computeToCompute(VkCommandBuffer cmd) {
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

}  // namespace

void recordSatBuild(VkCommandBuffer cmd, SatPipelines& pipelines, const SatTable& table, VkImageView source,
                    const SatScratch& scratch) {
  const gpu::SatBuildPush push = buildPush(pipelines, table, &scratch);
  const uint32_t strips = stripCount(table.width);
  VkDescriptorImageInfo image_info{VK_NULL_HANDLE, source, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkWriteDescriptorSet source_write = writeImage(0, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, &image_info);
  auto pass = [&](const char* shader, bool reads_source) -> const Pipeline& {
    const Pipeline& p = pipelines.get(shader, table.encoding, table.source);
    p.bind(cmd);
    if (reads_source) p.pushDescriptors(cmd, {source_write});
    p.pushConstants(cmd, &push, sizeof(push));
    return p;
  };
  memoryBarrier(
      cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  pass("texture/sat_rows.comp", true);
  vkCmdDispatch(cmd, groupCount(table.height, 8), 1, 1);
  computeToCompute(cmd);
  pass("texture/sat_mean.comp", false);
  vkCmdDispatch(cmd, 1, 1, 1);
  computeToCompute(cmd);
  pass("texture/sat_columns.comp", true);
  vkCmdDispatch(cmd, groupCount(strips, 8), 1, 1);
  memoryBarrier(
      cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

void recordSatCopyFloor(VkCommandBuffer cmd, SatPipelines& pipelines, const SatTable& table, VkImageView source) {
  const gpu::SatBuildPush push = buildPush(pipelines, table, nullptr);
  VkDescriptorImageInfo image_info{VK_NULL_HANDLE, source, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const Pipeline& p = pipelines.get("texture/sat_copy_floor.comp", table.encoding, table.source);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  p.bind(cmd);
  p.pushDescriptors(cmd, {writeImage(0, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, &image_info)});
  p.pushConstants(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, groupCount(table.width, 8), groupCount(table.height, 8), 1);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

SatTable buildSat(SatPipelines& pipelines, const GpuTexture& texture, const SatBuildOptions& options,
                  std::vector<BuildRecord>* records) {
  if (texture.dimension != 2)
    throw InputError("textures." + texture.name + ": a summed-area table (filter mode 'sat') needs a 2D texture; '" +
                     texture.name + "' is " + std::to_string(texture.dimension) + "D");
  const Device& device = pipelines.device();
  const SatSource source = satSourceFor(texture.format, texture.color_space);
  const uint32_t width = texture.extent.width, height = texture.extent.height;
  const SatEncoding encoding = options.encoding.value_or(defaultSatEncoding(source, width, height));
  SatTable table = createSatTable(device, width, height, source, encoding);
  SatScratch scratch = createSatScratch(device, table);
  Buffer header(device, sizeof(gpu::SatHeader), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                "summed-area table header of texture '" + texture.name + "'");
  table.build_ms = 1e3 * device.submitAndWait([&](VkCommandBuffer cmd) {
    recordSatBuild(cmd, pipelines, table, texture.image.view(), scratch);
    VkBufferCopy region{0, 0, sizeof(gpu::SatHeader)};
    vkCmdCopyBuffer(cmd, table.buffer.handle(), header.handle(), 1, &region);
    bufferBarrier(cmd, header.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  table.offsets = header.as<gpu::SatHeader>()->offset;
  if (records) {
    BuildRecord record{texture.name, "summed-area table (" + satEncodingName(encoding) + ")", table.bytes(),
                       table.build_ms};
    record.kind = BuildKind::SummedAreaTable;
    records->push_back(std::move(record));
  }
  return table;
}

std::vector<double> readSatEntries(const Device& device, const SatTable& table) {
  const std::vector<uint8_t> bytes = readBufferBytes(device, table.buffer);
  const size_t entries = (size_t(table.width) + 1) * (size_t(table.height) + 1);
  const uint8_t* data = bytes.data() + SAT_HEADER_WORDS * 16;
  std::vector<double> out(entries * 4);
  for (size_t e = 0; e < entries; ++e) {
    const uint8_t* p = data + e * satEntryBytes(table.encoding);
    for (int c = 0; c < 4; ++c) {
      double v = 0;
      switch (table.encoding) {
        case SatEncoding::U32: {
          uint32_t u;
          std::memcpy(&u, p + 4 * c, 4);
          v = u;
          break;
        }
        case SatEncoding::U64: {
          uint64_t u;
          std::memcpy(&u, p + 8 * c, 8);
          v = double(u);
          break;
        }
        case SatEncoding::F32:
        case SatEncoding::F32Offset: {
          float f;
          std::memcpy(&f, p + 4 * c, 4);
          v = f;
          break;
        }
        case SatEncoding::F64Offset: {
          std::memcpy(&v, p + 8 * c, 8);
          break;
        }
      }
      out[e * 4 + c] = v;
    }
  }
  return out;
}

}  // namespace tf
