// The range of values a conformant Vulkan sampler may return for a pixel, derived from the
// device's precision the way the Vulkan conformance tests do it: the LOD anywhere between
// log2 of the max and log2 of the sum of the derivative components (widened by the LOD
// precision), sub-texel positions off by up to 2^-subTexelPrecisionBits of a texel, and the
// level blend weight off by up to 2^-mipmapPrecisionBits. The derivatives are the 2x2-quad ones
// the hardware uses (the G-buffer's), so the quad convention is part of the input.
#pragma once

#include <limits>

#include <glm/glm.hpp>

#include "filters/cpu_texture.h"
#include "filters/footprint.h"
#include "scene/filter_registry.h"

namespace tf {

struct SamplerPrecision {
  int sub_texel_bits = 8;
  int mipmap_bits = 4;
  double value_epsilon = 2.0 / 255.0;  // filtering arithmetic and sRGB decode in the sampler
};

struct ValueRange {
  glm::dvec4 lo{std::numeric_limits<double>::infinity()};
  glm::dvec4 hi{-std::numeric_limits<double>::infinity()};
  void add(const glm::dvec4& v) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  bool contains(const glm::vec4& v, double eps) const {
    for (int c = 0; c < 3; ++c)
      if (!(v[c] >= lo[c] - eps && v[c] <= hi[c] + eps)) return false;
    return true;
  }
};

// For hw-nearest, hw-bilinear, hw-nearest-mip-nearest, hw-linear-mip-nearest and hw-trilinear.
ValueRange acceptedSamplerRange(const FilterMode& hardware_mode, const CpuTexture& texture, const CpuFootprint& f,
                                const LodParams& lod, const SamplerPrecision& precision);

}  // namespace tf
