// How a texture's texels are stored on the device: the Vulkan format for a (format, colour
// space) pair, its size, the encoding id compute shaders use to write it, and the OpenImageIO
// type of one channel (decoding and writing image files).
#pragma once

#include <OpenImageIO/typedesc.h>
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "scene/scene.h"
#include "shared_types.h"

namespace tf {

// What compute shaders write for a (format, colour space) pair: the values are TEXEL_*.
enum class TexelEncoding : uint32_t {
  Rgba8Unorm = TEXEL_RGBA8_UNORM,
  Rgba8Srgb = TEXEL_RGBA8_SRGB,
  Rgba16Unorm = TEXEL_RGBA16_UNORM,
  Rgba16F = TEXEL_RGBA16F,
  Rgba32F = TEXEL_RGBA32F,
};

VkFormat vulkanFormat(TexelFormat format, ColorSpace color_space);
uint32_t bytesPerTexel(TexelFormat format);
TexelEncoding texelEncoding(TexelFormat format, ColorSpace color_space);
std::string texelFormatName(TexelFormat format);
OIIO::TypeDesc channelType(TexelFormat format);  // UINT8, UINT16, HALF or FLOAT

}  // namespace tf
