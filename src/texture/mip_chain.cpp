// Compute-shader mip chains in a storage buffer: one dispatch per level (split into bands of
// rows or slices where a level is larger than maxStorageBufferRange), then one copy into the image.
#include "texture/mip_chain.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/errors.h"
#include "mip_types.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/shader_library.h"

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

void recordCopyChainToImage(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                            const Image& image, uint32_t first, uint32_t count) {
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

const Pipeline& MipChainBuilder::pipeline(bool copy_floor, uint32_t encoding, bool odd_x, bool rows) {
  auto key = std::make_tuple(copy_floor, encoding, odd_x, rows);
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return it->second;
  PipelineLayoutDesc layout;
  layout.bindings = {{MIP_BINDING_SRC, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                     {MIP_BINDING_DST, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  layout.push_constant_size = sizeof(gpu::MipPush);
  // A level one row high runs as 64 x 1 groups, anything taller as 8 x 8.
  const uint32_t group_x = rows ? MIP_GROUP_1D : MIP_GROUP_2D, group_y = rows ? 1 : MIP_GROUP_2D;
  const char* shader = copy_floor ? "texture/copy_floor.comp" : "texture/mip_downsample.comp";
  Pipeline p = createComputePipeline(device_, shaders_.get(shader).spirv, layout,
                                     {{SPEC_MIP_ENCODING, encoding},
                                      {SPEC_MIP_ODD_X, odd_x ? 1u : 0u},
                                      {SPEC_MIP_GROUP_X, group_x},
                                      {SPEC_MIP_GROUP_Y, group_y}});
  return pipelines_.emplace(key, std::move(p)).first->second;
}

void MipChainBuilder::recordLevels(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                   uint32_t encoding, uint32_t base_level, bool copy_floor) {
  const VkDeviceSize limit = device_.properties().limits.maxStorageBufferRange;
  const VkDeviceSize align = std::max<VkDeviceSize>(device_.properties().limits.minStorageBufferOffsetAlignment, kVecBytes);
  for (uint32_t level = base_level + 1; level < layout.levels.size(); ++level) {
    const MipLevelLayout& s = layout.levels[level - 1];
    const MipLevelLayout& d = layout.levels[level];
    const bool three_d = d.extent.depth > 1 || s.extent.depth > 1;
    const bool rows = d.extent.height == 1 && d.extent.depth == 1;
    const Pipeline& p = pipeline(copy_floor, encoding, s.extent.width % 2 == 1 && s.extent.width > 1, rows);
    p.bind(cmd);
    // Bands: destination rows (1D/2D) or slices (3D) whose source and destination fit a binding.
    const uint32_t units = three_d ? d.extent.depth : d.extent.height;
    const VkDeviceSize src_unit = VkDeviceSize(s.row_vecs) * kVecBytes * (three_d ? s.extent.height : 1);
    const VkDeviceSize dst_unit = VkDeviceSize(d.row_vecs) * kVecBytes * (three_d ? d.extent.height : 1);
    // A band of u destination units reads at most 2u + 1 source units (plus alignment slack).
    if (3 * src_unit + align > limit || dst_unit + align > limit)
      throw DeviceError("mip chain: level " + std::to_string(level - 1) + " has rows or slices larger than " +
                        device_.name() + "'s maxStorageBufferRange (" + std::to_string(limit) + " bytes)");
    const uint32_t per_band = uint32_t(std::max<VkDeviceSize>(
        1, std::min((limit - align - src_unit) / (2 * src_unit), (limit - align) / dst_unit)));
    const uint32_t src_units = three_d ? s.extent.depth : s.extent.height;
    for (uint32_t first = 0; first < units; first += per_band) {
      const uint32_t count = std::min(per_band, units - first);
      const uint32_t src_first = src_units == 1 ? 0 : 2 * first;
      const uint32_t src_last = src_units == 1 ? 0 : std::min(2 * (first + count - 1) + 2, src_units - 1);
      const VkDeviceSize src_begin = s.offset + VkDeviceSize(src_first) * src_unit;
      const VkDeviceSize src_offset = src_begin / align * align;
      const VkDeviceSize src_end = s.offset + VkDeviceSize(src_last + 1) * src_unit;
      const VkDeviceSize dst_begin = d.offset + VkDeviceSize(first) * dst_unit;
      const VkDeviceSize dst_offset = dst_begin / align * align;
      const VkDeviceSize dst_end = d.offset + VkDeviceSize(first + count) * dst_unit;
      VkDescriptorBufferInfo src_info{chain.handle(), src_offset, src_end - src_offset};
      VkDescriptorBufferInfo dst_info{chain.handle(), dst_offset, dst_end - dst_offset};
      p.pushDescriptors(cmd, {writeBuffer(MIP_BINDING_SRC, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &src_info),
                              writeBuffer(MIP_BINDING_DST, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &dst_info)});
      gpu::MipPush push{};
      push.src_size = {s.extent.width, s.extent.height, s.extent.depth, 0};
      push.dst_size = {d.extent.width, d.extent.height, d.extent.depth, 0};
      push.addressing = {int32_t(s.row_vecs), int32_t(d.row_vecs),
                         int32_t((int64_t(s.offset) - int64_t(src_offset)) / int64_t(kVecBytes)),
                         int32_t((int64_t(d.offset) - int64_t(dst_offset)) / int64_t(kVecBytes))};
      push.band = {three_d ? 0 : first, three_d ? first : 0, 0, 0};
      p.pushConstants(cmd, &push, sizeof(push));
      if (rows)
        vkCmdDispatch(cmd, groupCount(d.row_vecs, MIP_GROUP_1D), 1, 1);
      else
        vkCmdDispatch(cmd, groupCount(d.row_vecs, MIP_GROUP_2D),
                      groupCount(three_d ? d.extent.height : count, MIP_GROUP_2D), three_d ? count : 1);
    }
    // The level just written is the next dispatch's source (and, at the end, the copy's).
    bufferBarrier(cmd, chain.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  }
}

void MipChainBuilder::recordDispatches(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                       uint32_t encoding, uint32_t base_level) {
  recordLevels(cmd, chain, layout, encoding, base_level, false);
}

void MipChainBuilder::recordCopyFloor(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                      uint32_t encoding) {
  recordLevels(cmd, chain, layout, encoding, 0, true);
}

}  // namespace tf
