// The mip chain built on the device by compute shaders (shaders/texture/mip_downsample.comp):
// every level is made in a storage buffer from the one above it, one dispatch per level, with
// the energy-conserving polyphase box (weights in the shader; the fp64 twin is mip_reference),
// and the finished levels are copied into the image. On lavapipe this is several times faster
// than texelFetch/imageStore through image views, and than vkCmdBlitImage (bench-build).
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
void recordCopyChainToImage(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout,
                            const Image& image, uint32_t first, uint32_t count);

class MipChainBuilder {
 public:
  MipChainBuilder(const Device& device, ShaderLibrary& shaders) : device_(device), shaders_(shaders) {}

  // Records the dispatches that build levels base_level+1 .. last in `chain` (laid out as
  // `layout`, usage STORAGE_BUFFER) from level base_level, which earlier commands wrote. Ends with
  // a barrier making the levels visible to transfers and compute shaders.
  void recordDispatches(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout, uint32_t encoding,
                        uint32_t base_level);

  // The bandwidth floor (shaders/texture/copy_floor.comp): the dispatches, bindings and bytes of
  // recordDispatches from level 0 without the filtering (the levels get garbage).
  void recordCopyFloor(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout, uint32_t encoding);

 private:
  const Pipeline& pipeline(bool copy_floor, uint32_t encoding, bool odd_x, bool rows);
  void recordLevels(VkCommandBuffer cmd, const Buffer& chain, const MipBufferLayout& layout, uint32_t encoding,
                    uint32_t base_level, bool copy_floor);

  const Device& device_;
  ShaderLibrary& shaders_;
  std::map<std::tuple<bool, uint32_t, bool, bool>, Pipeline> pipelines_;
};

}  // namespace tf
