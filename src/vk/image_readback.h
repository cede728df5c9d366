// Copies one level of a device image back to the host (tests, `texfilter mips`, comparisons).
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace tf {

class Device;
class Image;

// The image must be in `layout` (it is returned to it). Returns tightly packed texels of
// `bytes_per_texel` bytes each, rows top to bottom, slices front to back.
std::vector<uint8_t> readImageLevel(const Device& device, const Image& image, uint32_t level, uint32_t bytes_per_texel,
                                    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

}  // namespace tf
