// How a texture's texels are stored on the device: the Vulkan format for a (format, colour
// space) pair, its size, and the encoding id compute shaders use to write it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "scene/scene.h"

namespace tf {

VkFormat vulkanFormat(TexelFormat format, ColorSpace color_space);
uint32_t bytesPerTexel(TexelFormat format);
uint32_t texelEncoding(TexelFormat format, ColorSpace color_space);  // TEXEL_* in shared_types.h
std::string texelFormatName(TexelFormat format);

}  // namespace tf
