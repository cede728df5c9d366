// Filter mode -> sampler state.
#include "render/sampler_factory.h"

#include <algorithm>

namespace tf {

VkSamplerAddressMode vulkanWrap(WrapMode wrap) {
  switch (wrap) {
    case WrapMode::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case WrapMode::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case WrapMode::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case WrapMode::ClampToBorder: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

static VkBorderColor vulkanBorder(BorderColor color) {
  switch (color) {
    case BorderColor::TransparentBlack: return VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    case BorderColor::OpaqueBlack: return VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
    case BorderColor::OpaqueWhite: return VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
  }
  return VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
}

VkSamplerCreateInfo samplerInfoFor(const FilterMode& mode, const SamplerDesc& sampler) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.addressModeU = vulkanWrap(sampler.wrap[0]);
  info.addressModeV = vulkanWrap(sampler.wrap[1]);
  info.addressModeW = vulkanWrap(sampler.wrap[2]);
  info.borderColor = vulkanBorder(sampler.border_color);
  info.mipLodBias = sampler.lod_bias;
  info.minLod = sampler.min_lod;
  info.maxLod = sampler.max_lod;
  const SamplerState& state = mode.traits().sampler;
  info.magFilter = info.minFilter = state.texel == TexelFilter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
  info.mipmapMode = state.mip == MipFilter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  switch (state.levels) {
    case SamplerLevels::Level0:
      // Level 0 only: hw-nearest and hw-bilinear have no mip chain; custom modes fetch texels
      // themselves and leave the sampler nothing to add.
      info.minLod = info.maxLod = 0.0f;
      if (!mode.isHardware()) info.mipLodBias = 0.0f;
      break;
    case SamplerLevels::SceneClamp: break;
    case SamplerLevels::Unclamped:
      // Our shader picks the level (bias and clamps included) and passes it to textureLod: a
      // sampler over every level that adds nothing of its own.
      info.mipLodBias = info.minLod = 0.0f;
      info.maxLod = VK_LOD_CLAMP_NONE;
      break;
  }
  if (state.anisotropic) {
    info.anisotropyEnable = VK_TRUE;
    info.maxAnisotropy = mode.max_anisotropy > 0 ? float(mode.max_anisotropy) : std::max(1.0f, sampler.max_anisotropy);
  }
  return info;
}

}  // namespace tf
