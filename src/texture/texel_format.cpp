// Texel format tables.
#include "texture/texel_format.h"

namespace tf {

VkFormat vulkanFormat(TexelFormat format, ColorSpace color_space) {
  switch (format) {
    case TexelFormat::Rgba8:
      return color_space == ColorSpace::Srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    case TexelFormat::Rgba16: return VK_FORMAT_R16G16B16A16_UNORM;
    case TexelFormat::Rgba16F: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case TexelFormat::Rgba32F: return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

uint32_t bytesPerTexel(TexelFormat format) {
  switch (format) {
    case TexelFormat::Rgba8: return 4;
    case TexelFormat::Rgba16:
    case TexelFormat::Rgba16F: return 8;
    case TexelFormat::Rgba32F: return 16;
  }
  return 0;
}

TexelEncoding texelEncoding(TexelFormat format, ColorSpace color_space) {
  switch (format) {
    case TexelFormat::Rgba8:
      return color_space == ColorSpace::Srgb ? TexelEncoding::Rgba8Srgb : TexelEncoding::Rgba8Unorm;
    case TexelFormat::Rgba16: return TexelEncoding::Rgba16Unorm;
    case TexelFormat::Rgba16F: return TexelEncoding::Rgba16F;
    case TexelFormat::Rgba32F: return TexelEncoding::Rgba32F;
  }
  return TexelEncoding::Rgba8Unorm;
}

std::string texelFormatName(TexelFormat format) {
  switch (format) {
    case TexelFormat::Rgba8: return "rgba8";
    case TexelFormat::Rgba16: return "rgba16";
    case TexelFormat::Rgba16F: return "rgba16f";
    case TexelFormat::Rgba32F: return "rgba32f";
  }
  return "?";
}

OIIO::TypeDesc channelType(TexelFormat format) {
  switch (format) {
    case TexelFormat::Rgba8: return OIIO::TypeDesc::UINT8;
    case TexelFormat::Rgba16: return OIIO::TypeDesc::UINT16;
    case TexelFormat::Rgba16F: return OIIO::TypeDesc::HALF;
    case TexelFormat::Rgba32F: return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

}  // namespace tf
