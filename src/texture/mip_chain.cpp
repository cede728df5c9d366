// Compute-shader mip chains in a storage buffer: one dispatch per level (split into bands of
// rows or slices where a level is larger than maxStorageBufferRange), then one copy into the image.
#include "texture/mip_chain.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "core/errors.h"
#include "mip_types.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/pipeline_cache.h"
#include "vk/shader_library.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

constexpr VkDeviceSize kVecBytes = 16;

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

}  // namespace

MipBufferLayout mipBufferLayout(VkExtent3D extent, uint32_t levels, TexelFormat format, VkDeviceSize alignment) {
  alignment = std::max(alignment, kVecBytes);
  MipBufferLayout layout;
  layout.format = format;
  const uint32_t texels_per_vec = uint32_t(kVecBytes / bytesPerTexel(format));
  for (uint32_t l = 0; l < levels; ++l) {
    MipLevelLayout level;
    level.extent = mipExtent(extent, l);
    level.offset = alignUp(layout.bytes, alignment);
    level.row_vecs = (level.extent.width + texels_per_vec - 1) / texels_per_vec;
    level.row_texels = level.row_vecs * texels_per_vec;
    level.bytes = VkDeviceSize(level.row_vecs) * kVecBytes * level.extent.height * level.extent.depth;
    layout.bytes = level.offset + level.bytes;
    layout.levels.push_back(level);
  }
  return layout;
}

void writeMipLevel(void* mapped, const MipBufferLayout& layout, uint32_t level, const uint8_t* texels) {
  const MipLevelLayout& l = layout.levels.at(level);
  const size_t row_bytes = size_t(l.extent.width) * bytesPerTexel(layout.format);
  const size_t pitch = size_t(l.row_vecs) * kVecBytes;
  auto* dst = static_cast<uint8_t*>(mapped) + l.offset;
  const size_t rows = size_t(l.extent.height) * l.extent.depth;
  if (row_bytes == pitch) {
    std::memcpy(dst, texels, rows * pitch);
    return;
  }
  for (size_t r = 0; r < rows; ++r) {
    std::memcpy(dst + r * pitch, texels + r * row_bytes, row_bytes);
    std::memset(dst + r * pitch + row_bytes, 0, pitch - row_bytes);
  }
}

MipChainMemory mipChainMemory(VkExtent3D extent, uint32_t levels, TexelFormat format) {
  MipChainMemory memory;
  for (uint32_t l = 0; l < levels; ++l) {
    VkExtent3D e = mipExtent(extent, l);
    uint64_t bytes = uint64_t(e.width) * e.height * e.depth * bytesPerTexel(format);
    if (l == 0) memory.level0_bytes = bytes;
    memory.chain_bytes += bytes;
  }
  return memory;
}

void recordCopyChainToImage(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout, const Image& image,
                            uint32_t first, uint32_t count) {
  std::vector<VkBufferImageCopy> regions;
  for (uint32_t level = first; level < first + count; ++level) {
    const MipLevelLayout& l = layout.levels.at(level);
    VkBufferImageCopy region{};
    region.bufferOffset = l.offset;
    region.bufferRowLength = l.row_texels;
    region.bufferImageHeight = l.extent.height;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    region.imageExtent = l.extent;
    regions.push_back(region);
  }
  if (regions.empty()) return;
  vkCmdCopyBufferToImage(cmd, chain.handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         uint32_t(regions.size()), regions.data());
}

MipChainJob::~MipChainJob() { release(); }

void MipChainJob::release() {
  for (VkBufferView view : views_) vkDestroyBufferView(device_, view, nullptr);
  views_.clear();
}

MipChainJob::MipChainJob(MipChainJob&& other) noexcept { *this = std::move(other); }

MipChainJob& MipChainJob::operator=(MipChainJob&& other) noexcept {
  if (this != &other) {
    release();
    device_ = other.device_;
    views_ = std::move(other.views_);
    other.views_.clear();
  }
  return *this;
}

VkBufferView MipChainJob::addView(const Buffer& buffer, VkDeviceSize offset, VkDeviceSize range) {
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer.handle();
  info.format = VK_FORMAT_R32G32B32A32_UINT;
  info.offset = offset;
  info.range = range;
  VkBufferView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBufferView(device_, &info, nullptr, &view));
  views_.push_back(view);
  return view;
}

const Pipeline& MipChainBuilder::pipeline(bool copy_floor, uint32_t encoding,
                                          std::tuple<uint32_t, uint32_t, uint32_t> taps, bool column) {
  const char* shader = copy_floor ? "texture/copy_floor.comp" : "texture/mip_downsample.comp";
  return device_.pipelines().compute(shaders_, shader,
                                     {{SPEC_MIP_ENCODING, encoding},
                                      {SPEC_MIP_TAPS_X, std::get<0>(taps)},
                                      {SPEC_MIP_TAPS_Y, std::get<1>(taps)},
                                      {SPEC_MIP_TAPS_Z, std::get<2>(taps)},
                                      {SPEC_MIP_COLUMN, column ? 1u : 0u}});
}

MipChainJob MipChainBuilder::recordLevels(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                          uint32_t encoding, uint32_t base_level, bool copy_floor) {
  const VkPhysicalDeviceLimits& limits = device_.properties().limits;
  // Source: a uniform texel buffer view; destination: a storage buffer binding.
  const VkDeviceSize src_limit = VkDeviceSize(limits.maxTexelBufferElements) * kVecBytes;
  const VkDeviceSize dst_limit = limits.maxStorageBufferRange;
  const VkDeviceSize src_align = std::max<VkDeviceSize>(limits.minTexelBufferOffsetAlignment, kVecBytes);
  const VkDeviceSize dst_align = std::max<VkDeviceSize>(limits.minStorageBufferOffsetAlignment, kVecBytes);
  MipChainJob job(device_.device());
  for (uint32_t level = base_level + 1; level < layout.levels.size(); ++level) {
    const MipLevelLayout& s = layout.levels[level - 1];
    const MipLevelLayout& d = layout.levels[level];
    const bool three_d = d.extent.depth > 1 || s.extent.depth > 1;
    auto taps = [](uint32_t n) { return n == 1 ? 1u : n % 2 == 0 ? 2u : 3u; };
    const bool column = d.row_vecs == 1 && d.extent.height > 1;
    const Pipeline& p =
        pipeline(copy_floor, encoding, {taps(s.extent.width), taps(s.extent.height), taps(s.extent.depth)}, column);
    p.bind(cmd);
    // Bands: destination rows (1D/2D) or slices (3D) whose source and destination fit a binding.
    const uint32_t units = three_d ? d.extent.depth : d.extent.height;
    const VkDeviceSize src_unit = VkDeviceSize(s.row_vecs) * kVecBytes * (three_d ? s.extent.height : 1);
    const VkDeviceSize dst_unit = VkDeviceSize(d.row_vecs) * kVecBytes * (three_d ? d.extent.height : 1);
    // A band of u destination units reads at most 2u + 1 source units (plus alignment slack).
    if (3 * src_unit + src_align > src_limit || dst_unit + dst_align > dst_limit)
      throw DeviceError("mip chain: level " + std::to_string(level - 1) + " has rows or slices larger than " +
                        device_.name() + "'s texel buffer or storage buffer range");
    const uint32_t per_band = uint32_t(std::max<VkDeviceSize>(
        1, std::min((src_limit - src_align - src_unit) / (2 * src_unit), (dst_limit - dst_align) / dst_unit)));
    const uint32_t src_units = three_d ? s.extent.depth : s.extent.height;
    for (uint32_t first = 0; first < units; first += per_band) {
      const uint32_t count = std::min(per_band, units - first);
      const uint32_t src_first = src_units == 1 ? 0 : 2 * first;
      const uint32_t src_last = src_units == 1 ? 0 : std::min(2 * (first + count - 1) + 2, src_units - 1);
      const VkDeviceSize src_offset = (s.offset + VkDeviceSize(src_first) * src_unit) / src_align * src_align;
      const VkDeviceSize src_end = s.offset + VkDeviceSize(src_last + 1) * src_unit;
      const VkDeviceSize dst_offset = (d.offset + VkDeviceSize(first) * dst_unit) / dst_align * dst_align;
      const VkDeviceSize dst_end = d.offset + VkDeviceSize(first + count) * dst_unit;
      VkBufferView src_view = job.addView(chain, src_offset, src_end - src_offset);
      VkDescriptorBufferInfo dst_info{chain.handle(), dst_offset, dst_end - dst_offset};
      VkWriteDescriptorSet src_write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      src_write.dstBinding = MIP_BINDING_SRC;
      src_write.descriptorCount = 1;
      src_write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
      src_write.pTexelBufferView = &src_view;
      p.pushDescriptors(cmd, {src_write, writeBuffer(MIP_BINDING_DST, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &dst_info)});
      gpu::MipPush push{};
      push.src_size = {s.extent.width, s.extent.height, s.extent.depth, 0};
      push.dst_size = {d.extent.width, d.extent.height, d.extent.depth, 0};
      push.addressing = {int32_t(s.row_vecs), int32_t(d.row_vecs),
                         int32_t((int64_t(s.offset) - int64_t(src_offset)) / int64_t(kVecBytes)),
                         int32_t((int64_t(d.offset) - int64_t(dst_offset)) / int64_t(kVecBytes))};
      push.band = {three_d ? 0 : first, three_d ? first : 0, 0, 0};
      p.pushConstants(cmd, &push, sizeof(push));
      const uint32_t rows = three_d ? d.extent.height : count;
      if (column)
        vkCmdDispatch(cmd, groupCount(rows, MIP_GROUP_SIZE), 1, three_d ? count : 1);
      else
        vkCmdDispatch(cmd, groupCount(d.row_vecs, MIP_GROUP_SIZE), rows, three_d ? count : 1);
    }
    // The level just written is the next dispatch's source (and, at the end, the copy's).
    bufferBarrier(cmd, chain.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  }
  return job;
}

MipChainJob MipChainBuilder::recordDispatches(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                              uint32_t encoding, uint32_t base_level) {
  return recordLevels(cmd, chain, layout, encoding, base_level, false);
}

MipChainJob MipChainBuilder::recordCopyFloor(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                             uint32_t encoding) {
  return recordLevels(cmd, chain, layout, encoding, 0, true);
}

}  // namespace tf
