// Accepted sampler results, by evaluating the filter over the allowed LOD range, sub-texel
// offsets and blend weights.
#include "eval/sampler_tolerance.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tf {

namespace {

// The texel-space perturbations allowed by sub-texel precision, in normalized units of `level`.
std::vector<glm::dvec3> coordinateOffsets(const CpuTexture& t, int level, double delta_texels) {
  glm::dvec3 d = delta_texels / glm::dvec3(t.sizes[level]);
  std::vector<glm::dvec3> out;
  for (int x = -1; x <= 1; ++x)
    for (int y = (t.dimension >= 2 ? -1 : 0); y <= (t.dimension >= 2 ? 1 : 0); ++y)
      for (int z = (t.dimension == 3 ? -1 : 0); z <= (t.dimension == 3 ? 1 : 0); ++z)
        out.push_back(d * glm::dvec3(x, y, z));
  return out;
}

ValueRange levelRange(const CpuTexture& t, glm::dvec3 coord, int level, bool linear, double delta) {
  ValueRange r;
  for (const auto& o : coordinateOffsets(t, level, delta))
    r.add(linear ? t.linear(coord + o, level) : t.nearest(coord + o, level));
  return r;
}

}  // namespace

ValueRange acceptedSamplerRange(const FilterMode& mode, const CpuTexture& t, const CpuFootprint& f,
                                const LodParams& lod, const SamplerPrecision& precision) {
  const double delta = std::ldexp(1.0, -precision.sub_texel_bits);
  const double blend = std::ldexp(1.0, -precision.mipmap_bits);
  const SamplerState& sampler = mode.traits().sampler;
  const bool linear = sampler.texel == TexelFilter::Linear;
  ValueRange range;
  if (!mode.needsMipChain()) {
    return levelRange(t, f.coord, 0, linear, delta);
  }
  // Scale factor bounds of the Vulkan specification (per axis: max component <= f <= sum).
  glm::dvec3 ax = glm::abs(f.dx), ay = glm::abs(f.dy);
  double lo_rho = std::max(std::max({ax.x, ax.y, ax.z}), std::max({ay.x, ay.y, ay.z}));
  double hi_rho = std::max(ax.x + ax.y + ax.z, ay.x + ay.y + ay.z);
  double lambda_lo = clampLod(safeLog2(lo_rho) - blend, lod, t.levelCount());
  double lambda_hi = clampLod(safeLog2(hi_rho) + blend, lod, t.levelCount());
  std::vector<double> lambdas = {lambda_lo, lambda_hi};
  for (double k = std::ceil(lambda_lo * 2) / 2; k < lambda_hi; k += 0.5) lambdas.push_back(k);
  for (double lambda : lambdas) {
    if (sampler.mip == MipFilter::Nearest) {
      ValueRange r = levelRange(t, f.coord, nearestLevel(lambda), linear, delta);
      range.add(r.lo);
      range.add(r.hi);
      continue;
    }
    // Trilinear: the two levels around lambda, blended with a weight off by up to `blend`.
    int lo = int(std::floor(lambda));
    int hi = std::min(lo + 1, t.levelCount() - 1);
    ValueRange a = levelRange(t, f.coord, lo, true, delta);
    ValueRange b = levelRange(t, f.coord, hi, true, delta);
    double frac = lambda - lo;
    for (double w : {std::clamp(frac - blend, 0.0, 1.0), std::clamp(frac + blend, 0.0, 1.0)}) {
      range.add(glm::mix(a.lo, b.lo, w));
      range.add(glm::mix(a.hi, b.hi, w));
      range.add(glm::mix(a.lo, b.hi, w));
      range.add(glm::mix(a.hi, b.lo, w));
    }
  }
  return range;
}

}  // namespace tf
