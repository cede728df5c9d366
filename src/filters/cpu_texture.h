// The CPU twin's view of a texture: every mip level in double-precision linear RGBA, with the
// wrap modes and border of the scene's sampler; the same texel access as
// shaders/include/texel_access.glsl.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tf {

class Device;
struct GpuTexture;

struct CpuSat;

struct CpuTexture {
  int dimension = 2;
  std::vector<glm::ivec3> sizes;                // per level
  std::vector<std::vector<glm::dvec4>> levels;  // x fastest, then y, then z
  std::array<WrapMode, 3> wrap{WrapMode::Repeat, WrapMode::Repeat, WrapMode::Repeat};
  glm::dvec4 border{0, 0, 0, 1};
  mutable std::shared_ptr<const CpuSat> sat;  // built on first use by the `sat` twin

  int levelCount() const { return int(levels.size()); }
  glm::dvec4 fetch(glm::ivec3 texel, int level) const;
  glm::dvec4 nearest(glm::dvec3 coord, int level) const;
  glm::dvec4 linear(glm::dvec3 coord, int level) const;
};

// Applies a wrap mode to texel index i on an axis of `size` texels; false: the border.
bool wrapTexel(int& i, int size, WrapMode mode);

// Reads every level of a device texture back and decodes it to linear (sRGB, UNORM, half, float).
CpuTexture readBackTexture(const Device& device, const GpuTexture& texture, const SamplerDesc& sampler);

glm::dvec4 borderColorOf(BorderColor color);

}  // namespace tf
