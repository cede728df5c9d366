// The mip chain built on the device by compute shaders (shaders/texture/mip_downsample_*.comp):
// one dispatch per level, each level filtered from the one above with the energy-conserving
// polyphase box (weights in shaders/include/mip_downsample.glsl; the fp64 twin is mip_reference).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

// What an image needs so MipChainBuilder can write it: the shaders read and write UINT views
// (lavapipe cannot store to R8G8B8A8_SRGB).
inline constexpr VkImageCreateFlags kMipChainImageFlags =
    VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT | VK_IMAGE_CREATE_EXTENDED_USAGE_BIT;
inline constexpr VkImageUsageFlags kMipChainImageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;

// The UINT format of the same texel size the shaders use for a texel encoding (TEXEL_*).
VkFormat mipViewFormat(uint32_t encoding);

// Device memory of a chain, computed from the level sizes.
struct MipChainMemory {
  uint64_t level0_bytes = 0;
  uint64_t chain_bytes = 0;  // every level, level 0 included
  double overhead() const { return level0_bytes ? double(chain_bytes - level0_bytes) / double(level0_bytes) : 0.0; }
};
MipChainMemory mipChainMemory(VkExtent3D extent, uint32_t levels, TexelFormat format);

// Keeps the per-level views alive until the recorded commands have run.
struct MipChainJob {
  std::vector<ImageView> views;
};

class MipChainBuilder {
 public:
  MipChainBuilder(const Device& device, ShaderLibrary& shaders) : device_(device), shaders_(shaders) {}

  // Records levels base_level+1 .. last of `image` (created with kMipChainImageFlags and
  // kMipChainImageUsage). Expects levels 0..base_level written, in TRANSFER_DST_OPTIMAL, and the
  // others undefined; leaves every level in SHADER_READ_ONLY_OPTIMAL, like recordBlitMipChain.
  MipChainJob record(VkCommandBuffer cmd, const Image& image, uint32_t encoding, uint32_t base_level = 0);

  // Only the dispatches and the barriers between them: every level already in GENERAL, left in
  // GENERAL (the benchmark times this part alone).
  void recordDispatches(VkCommandBuffer cmd, const Image& image, uint32_t encoding, uint32_t base_level,
                        MipChainJob& job);

 private:
  const Pipeline& pipelineFor(VkImageType type, uint32_t encoding);

  const Device& device_;
  ShaderLibrary& shaders_;
  std::map<std::pair<int, uint32_t>, Pipeline> pipelines_;
};

}  // namespace tf
