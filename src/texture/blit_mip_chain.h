// The vkCmdBlitImage mip chain: the hardware path, kept as the peer the compute-built chain is
// measured against.
#pragma once

#include <vulkan/vulkan.h>

namespace tf {

class Image;

// Expects level 0 in TRANSFER_DST_OPTIMAL (just written) and the other levels undefined; leaves
// every level in SHADER_READ_ONLY_OPTIMAL.
void recordBlitMipChain(VkCommandBuffer cmd, const Image& image);

}  // namespace tf
