// Copies one level of a device image, or a whole device buffer, back to the host (tests, `texfilter
// mips`, comparisons).
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace tf {

class Device;
class Image;
class Buffer;

// The image must be in `layout` (it is returned to it). Returns tightly packed texels of
// `bytes_per_texel` bytes each, rows top to bottom, slices front to back.
std::vector<uint8_t> readImageLevel(const Device& device, const Image& image, uint32_t level, uint32_t bytes_per_texel,
                                    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

// All of `buffer` (made with VK_BUFFER_USAGE_TRANSFER_SRC_BIT), once the device's earlier work is done.
std::vector<uint8_t> readBufferBytes(const Device& device, const Buffer& buffer);

}  // namespace tf
