// Texture creation: upload or generate level 0 (and upload a file's own MIP levels), then build
// the rest of the mip chain with compute shaders if the scene needs one.
#include "texture/gpu_texture.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <optional>

#include "core/errors.h"
#include "texture/mip_chain.h"
#include "texture/open_image_files.h"
#include "texture/procedural_texture.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/image_readback.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

VkImageType imageType(int dimension) {
  return dimension == 1 ? VK_IMAGE_TYPE_1D : dimension == 3 ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
}

uint64_t texelCount(VkExtent3D e) { return uint64_t(e.width) * e.height * e.depth; }

// Creates the image of `texture` (name, dimension, format, colour space, extent and levels set)
// and fills it from `chain`, laid out as `layout` for texture.levels levels, whose first
// `stored_levels` levels are written (by the host, or by `fill` on the device): builds the
// levels below them with compute shaders, then copies every level into the image.
void createAndFill(const Device& device, ShaderLibrary& shaders, GpuTexture& texture, const Buffer& chain,
                   const MipBufferLayout& layout, uint32_t stored_levels,
                   const std::function<void(VkCommandBuffer)>& fill, const TextureBuildOptions& options,
                   const std::string& source, std::vector<BuildRecord>* records) {
  const bool build_on_device = stored_levels < texture.levels;
  VkFormat format = vulkanFormat(texture.format, texture.color_space);
  VkFormatFeatureFlags2 needed = VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT |
                                 VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if (!device.formatSupports(format, needed))
    throw DeviceError(device.name() + " cannot sample texture '" + texture.name + "' in format " +
                      texelFormatName(texture.format));

  ImageDesc image_desc;
  image_desc.type = imageType(texture.dimension);
  image_desc.format = format;
  image_desc.extent = texture.extent;
  image_desc.mip_levels = texture.levels;
  image_desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  image_desc.name = "texture '" + texture.name + "'";
  texture.image = Image(device, image_desc);

  double fill_ms = 0, mips_ms = 0;
  if (fill)
    fill_ms = 1e3 * device.submitAndWait([&](VkCommandBuffer cmd) {
      fill(cmd);
      bufferBarrier(cmd, chain.handle(), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    });
  if (build_on_device) {
    MipChainBuilder builder(device, shaders);
    MipChainJob job;
    mips_ms = 1e3 * device.submitAndWait([&](VkCommandBuffer cmd) {
      job = builder.recordDispatches(cmd, chain, layout, uint32_t(texelEncoding(texture.format, texture.color_space)),
                                     stored_levels - 1);
    });
  }
  const double copy_ms = 1e3 * device.submitAndWait([&](VkCommandBuffer cmd) {
    imageBarrier(cmd, {texture.image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, 0,
                       texture.levels});
    recordCopyChainToImage(cmd, chain, layout, texture.image, 0, texture.levels);
    imageBarrier(
        cmd, {texture.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
              VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, texture.levels});
  });

  if (!records) return;
  const MipChainMemory memory = mipChainMemory(texture.extent, texture.levels, texture.format);
  const uint64_t stored_bytes = mipChainMemory(texture.extent, stored_levels, texture.format).chain_bytes;
  records->push_back({texture.name, source, stored_bytes, fill_ms + copy_ms});
  if (!options.mip_chain) return;
  std::string what = "mip chain (";
  if (stored_levels > 1) what += std::to_string(stored_levels) + " levels from the file";
  if (stored_levels > 1 && build_on_device) what += ", ";
  if (build_on_device)
    what += "compute shaders: levels " + std::to_string(stored_levels) + ".." + std::to_string(texture.levels - 1);
  what += ", " + std::to_string(texture.levels) + " levels)";
  BuildRecord chain_record{texture.name, what, memory.chain_bytes - memory.level0_bytes, mips_ms};
  chain_record.chain_bytes = memory.chain_bytes;
  chain_record.chain_overhead = memory.overhead();
  chain_record.kind = BuildKind::MipChain;
  records->push_back(chain_record);
}

VkBufferUsageFlags chainBufferUsage() { return kMipChainBufferUsage; }

}  // namespace

uint32_t maxTextureDimension(const Device& device, int dimension) {
  const VkPhysicalDeviceLimits& limits = device.properties().limits;
  if (dimension == 1) return limits.maxImageDimension1D;
  if (dimension == 3) return limits.maxImageDimension3D;
  return limits.maxImageDimension2D;
}

GpuTexture uploadTexture(const Device& device, ShaderLibrary& shaders, const HostTexture& host,
                         const TextureBuildOptions& options, std::vector<BuildRecord>* records) {
  if (host.levels.empty()) throw InputError(host.name + ": a texture needs level 0");
  GpuTexture texture;
  texture.name = host.name;
  texture.dimension = host.dimension;
  texture.color_space = host.color_space;
  texture.format = host.levels.front().format;
  texture.extent = {host.levels.front().width, host.levels.front().height, host.levels.front().depth};

  const uint32_t full = fullMipLevelCount(texture.extent);
  uint32_t stored = options.mip_chain && !options.rebuild_mips ? uint32_t(host.levels.size()) : 1;
  if (stored > full)
    throw InputError(host.name + ": " + std::to_string(stored) + " levels given, a full chain has " +
                     std::to_string(full));
  for (uint32_t level = 0; level < stored; ++level) {
    const TexelImage& image = host.levels[level];
    VkExtent3D e = mipExtent(texture.extent, level);
    if (image.width != e.width || image.height != e.height || image.depth != e.depth ||
        image.format != texture.format || image.bytes.size() != texelCount(e) * bytesPerTexel(texture.format))
      throw InputError(host.name + ": level " + std::to_string(level) + " is not the size or format of a mip level");
  }
  texture.levels = options.mip_chain ? full : 1;
  // The staging buffer is the chain buffer: the host writes the stored levels into it, the
  // device builds the rest in place (lavapipe's memory is all host memory).
  const MipBufferLayout layout = mipBufferLayout(texture.extent, texture.levels, texture.format,
                                                 device.properties().limits.minStorageBufferOffsetAlignment);
  Buffer chain(device, layout.bytes, chainBufferUsage(), true, "mip chain staging of texture '" + host.name + "'");
  for (uint32_t level = 0; level < stored; ++level)
    writeMipLevel(chain.mapped(), layout, level, host.levels[level].bytes.data());
  createAndFill(device, shaders, texture, chain, layout, stored, nullptr, options, "texture (file upload)", records);
  return texture;
}

GpuTexture buildTexture(const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                        const TextureBuildOptions& options, const std::string& field,
                        std::vector<BuildRecord>* records) {
  const uint32_t limit = maxTextureDimension(device, desc.dimension);
  if (desc.source == TextureSource::File) {
    HostTexture host;
    host.name = desc.name;
    host.dimension = desc.dimension;
    host.color_space = desc.color_space;
    auto format = desc.format_given ? std::optional<TexelFormat>(desc.format) : std::nullopt;
    // Only a scene that needs a mip chain reads a file's stored levels.
    if (options.mip_chain && !options.rebuild_mips)
      host.levels = options.files ? options.files->loadLevels(desc.path, limit, field + ".path", format)
                                  : loadImageFileLevels(desc.path, limit, field + ".path", format);
    else
      host.levels.push_back(options.files ? options.files->loadImage(desc.path, limit, field + ".path", format)
                                          : loadImageFile(desc.path, limit, field + ".path", format));
    if (desc.dimension == 1 && host.levels.front().height != 1)
      throw InputError(desc.path.string() + ": " + field + ".dimension: a 1D texture file must be one row high, got " +
                       std::to_string(host.levels.front().height) + " rows");
    // NaN/Inf texels poison every filtered pixel (and mip level) they touch: counted always,
    // replaced with 0 before upload when the scene says `sanitize: true`.
    uint64_t non_finite = 0;
    for (TexelImage& level : host.levels)
      non_finite += desc.sanitize ? replaceNonFiniteTexels(level) : countNonFiniteTexels(level);
    const size_t first_record = records ? records->size() : 0;
    GpuTexture texture = uploadTexture(device, shaders, host, options, records);
    if (records && records->size() > first_record) {
      (*records)[first_record].non_finite_texels = non_finite;
      (*records)[first_record].sanitized = desc.sanitize;
    }
    return texture;
  }

  GpuTexture texture;
  texture.name = desc.name;
  texture.dimension = desc.dimension;
  texture.color_space = desc.color_space;
  texture.format = desc.format;
  texture.extent = {desc.size[0], desc.size[1], desc.size[2]};
  for (int axis = 0; axis < desc.dimension; ++axis)
    if (desc.size[axis] > limit)
      throw InputError(field + ".size[" + std::to_string(axis) + "]: " + std::to_string(desc.size[axis]) +
                       " texels is larger than the device limit of " + std::to_string(limit) + " for a " +
                       std::to_string(desc.dimension) + "D texture");
  texture.levels = options.mip_chain ? fullMipLevelCount(texture.extent) : 1;
  const MipBufferLayout layout = mipBufferLayout(texture.extent, texture.levels, texture.format,
                                                 device.properties().limits.minStorageBufferOffsetAlignment);
  Buffer chain(device, layout.bytes, chainBufferUsage(), false, "mip chain of texture '" + desc.name + "'");
  // procedural.comp writes tightly packed rows into one binding: straight into the chain buffer
  // when its rows need no padding and it fits a binding, else into a buffer of its own whose rows
  // are then copied into place.
  const uint64_t row_bytes = uint64_t(texture.extent.width) * bytesPerTexel(texture.format);
  const uint64_t pitch = uint64_t(layout.levels[0].row_vecs) * 16;
  const bool padded = row_bytes != pitch || layout.bytes > device.properties().limits.maxStorageBufferRange;
  Buffer texels;
  if (padded)
    texels = Buffer(device, texelCount(texture.extent) * bytesPerTexel(texture.format),
                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, false,
                    "procedural texels of texture '" + desc.name + "'");
  ProceduralJob job;
  prepareProceduralTexture(device, shaders, desc, job);
  auto fill = [&](VkCommandBuffer cmd) {
    recordProceduralTexture(cmd, device, shaders, desc, padded ? texels : chain, job);
    if (!padded) return;
    bufferBarrier(cmd, texels.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    std::vector<VkBufferCopy> rows;
    const uint64_t row_count = uint64_t(texture.extent.height) * texture.extent.depth;
    if (row_bytes == pitch)
      rows.push_back({0, 0, row_count * row_bytes});
    else
      for (uint64_t r = 0; r < row_count; ++r) rows.push_back({r * row_bytes, r * pitch, row_bytes});
    vkCmdCopyBuffer(cmd, texels.handle(), chain.handle(), uint32_t(rows.size()), rows.data());
  };
  createAndFill(device, shaders, texture, chain, layout, 1, fill, options, "texture (procedural, compute)", records);
  return texture;
}

std::vector<TexelImage> readBackLevels(const Device& device, const GpuTexture& texture) {
  std::vector<TexelImage> levels;
  for (uint32_t level = 0; level < texture.levels; ++level) {
    VkExtent3D extent = mipExtent(texture.extent, level);
    TexelImage image;
    image.width = extent.width;
    image.height = extent.height;
    image.depth = extent.depth;
    image.format = texture.format;
    image.bytes = readImageLevel(device, texture.image, level, bytesPerTexel(texture.format));
    levels.push_back(std::move(image));
  }
  return levels;
}

}  // namespace tf
