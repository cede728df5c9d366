// The VkSampler state of each hardware filter mode, from the mode and the scene's sampler.
#pragma once

#include <vulkan/vulkan.h>

#include "scene/filter_registry.h"
#include "scene/scene.h"

namespace tf {

class Device;

// Custom modes read texels with texelFetch; their sampler is nearest without mips.
VkSamplerCreateInfo samplerInfoFor(const FilterMode& mode, const SamplerDesc& sampler);

VkSamplerAddressMode vulkanWrap(WrapMode wrap);

}  // namespace tf
