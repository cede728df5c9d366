// The mip chain built on the device by compute shaders (shaders/texture/mip_downsample.comp):
// every level is made in a buffer from the one above it, one dispatch per level, with the
// energy-conserving polyphase box (weights in the shader; the fp64 twin is mip_reference), and
// the finished levels are copied into the image in one command. On lavapipe buffer accesses cost
// a fraction of texelFetch/imageStore through image views; `texfilter bench-build` measures the
// chain against vkCmdBlitImage (texture/blit_mip_chain) and against its copy floor.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "scene/scene.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

// What a chain buffer is used as: the levels are read through a uniform texel buffer view,
// written as a storage buffer, and copied from.
inline constexpr VkBufferUsageFlags kMipChainBufferUsage =
    VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
    VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// Where each level lives in a chain buffer: rows padded to whole uvec4s (16 bytes), levels
// aligned for storage-buffer bindings.
struct MipLevelLayout {
  VkExtent3D extent{1, 1, 1};
  VkDeviceSize offset = 0;  // bytes
  uint32_t row_vecs = 0;    // uvec4s per row
  uint32_t row_texels = 0;  // texels per row, padding included (bufferRowLength of a copy)
  VkDeviceSize bytes = 0;
};

struct MipBufferLayout {
  TexelFormat format = TexelFormat::Rgba8;
  std::vector<MipLevelLayout> levels;
  VkDeviceSize bytes = 0;  // the whole buffer
};

// `alignment`: the device's minStorageBufferOffsetAlignment (at least 16 is used).
MipBufferLayout mipBufferLayout(VkExtent3D extent, uint32_t levels, TexelFormat format, VkDeviceSize alignment = 16);

// Copies tightly packed texels (TexelImage::bytes) into level `level` of a mapped chain buffer.
void writeMipLevel(void* mapped, const MipBufferLayout& layout, uint32_t level, const uint8_t* texels);

// Device memory of a chain, computed from the level sizes (as the image holds it).
struct MipChainMemory {
  uint64_t level0_bytes = 0;
  uint64_t chain_bytes = 0;  // every level, level 0 included
  double overhead() const { return level0_bytes ? double(chain_bytes - level0_bytes) / double(level0_bytes) : 0.0; }
};
MipChainMemory mipChainMemory(VkExtent3D extent, uint32_t levels, TexelFormat format);

// Records copies of levels [first, first + count) of a chain buffer into `image`, whose levels
// are in TRANSFER_DST_OPTIMAL.
void recordCopyChainToImage(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout, const Image& image,
                            uint32_t first, uint32_t count);

// The source views the recorded dispatches use; keep it until the commands have run.
class MipChainJob {
 public:
  MipChainJob() = default;
  explicit MipChainJob(VkDevice device) : device_(device) {}
  ~MipChainJob();
  MipChainJob(MipChainJob&& other) noexcept;
  MipChainJob& operator=(MipChainJob&& other) noexcept;
  MipChainJob(const MipChainJob&) = delete;
  MipChainJob& operator=(const MipChainJob&) = delete;

  VkBufferView addView(const Buffer& buffer, VkDeviceSize offset, VkDeviceSize range);

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  std::vector<VkBufferView> views_;
};

class MipChainBuilder {
 public:
  MipChainBuilder(const Device& device, ShaderLibrary& shaders) : device_(device), shaders_(shaders) {}

  // Records the dispatches that build levels base_level+1 .. last in `chain` (laid out as
  // `layout`, usage kMipChainBufferUsage) from level base_level, which earlier commands wrote.
  // Ends with a barrier making the levels visible to transfers and compute shaders.
  [[nodiscard]] MipChainJob recordDispatches(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                             uint32_t encoding, uint32_t base_level);

  // The bandwidth floor (shaders/texture/copy_floor.comp): the dispatches, bindings and bytes of
  // recordDispatches from level 0 without the filtering (the levels get garbage).
  [[nodiscard]] MipChainJob recordCopyFloor(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                                            uint32_t encoding);

 private:
  // taps: per axis (x, y, z) 1, 2 or 3, as SPEC_MIP_TAPS_*; column: SPEC_MIP_COLUMN.
  const Pipeline& pipeline(bool copy_floor, uint32_t encoding, std::tuple<uint32_t, uint32_t, uint32_t> taps,
                           bool column);
  MipChainJob recordLevels(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout, uint32_t encoding,
                           uint32_t base_level, bool copy_floor);

  const Device& device_;
  ShaderLibrary& shaders_;
};

}  // namespace tf
