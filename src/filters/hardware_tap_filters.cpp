// CPU twins of the hwtap-* modes whose kernel differs from a texel-fetch mode's
// (shaders/filters/hwtap_aniso.frag, hwtap_ewa.frag, shaders/include/hardware_taps.glsl), a
// probe being exact trilinear here where the shader's is the sampler's (fixed-point positions and
// level weights). hwtap-trilinear and hwtap-line have the kernels of trilinear and line, whose
// twins they use.
#include <algorithm>
#include <cmath>

#include "filters/cpu_filters.h"
#include "shared_types.h"

namespace tf {

namespace {

struct SegmentProbes {
  int k_max = 0;   // lattice probes at k * spacing, |k| <= k_max
  double phi = 0;  // the box's leftover past the last lattice point, in spacings
  double psi = 0;  // weight factor of the two end probes (none when 0)
};

SegmentProbes segmentProbes(double half_len, double spacing, int max_k) {
  double q = half_len / safeDivisor(spacing);
  SegmentProbes p;
  p.k_max = int(std::min(std::floor(q), double(max_k)));
  p.phi = std::clamp(q - p.k_max, 0.0, 1.0);
  p.psi = std::max(p.phi - HWTAP_END_PROBE_START, 0.0) / (1 - HWTAP_END_PROBE_START);
  return p;
}

glm::dvec4 tapsOnSegment(const CpuTexture& t, glm::dvec3 coord, glm::dvec2 dir, double half_len, double spacing,
                         double falloff, double lambda, int max_k) {
  SegmentProbes p = segmentProbes(half_len, spacing, max_k);
  glm::dvec4 sum(0);
  double weights = 0;
  for (int k = -p.k_max; k <= p.k_max; ++k) {
    double d = k * spacing;
    double w = std::exp(-falloff * d * d);
    sum += w * mipLinear(t, coord + glm::dvec3(dir * d, 0.0), lambda);
    weights += w;
  }
  if (p.psi > 0) {
    double d = (p.k_max + 0.5 * (1 + p.phi)) * spacing;
    double w = p.psi * std::exp(-falloff * d * d);
    sum += w * (mipLinear(t, coord + glm::dvec3(dir * d, 0.0), lambda) +
                mipLinear(t, coord - glm::dvec3(dir * d, 0.0), lambda));
    weights += 2 * w;
  }
  return sum / weights;
}

}  // namespace

int hardwareTapAnisoProbeCount(double major, double minor, int max_aniso) {
  minor = std::max(minor, major / max_aniso);
  SegmentProbes p = segmentProbes(0.5 * std::max(major - minor, 0.0), minor, max_aniso / 2);
  return 2 * p.k_max + 1 + (p.psi > 0 ? 2 : 0);
}

glm::dvec4 cpuHardwareTapAniso(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_aniso) {
  Ellipse e = footprintEllipse(f);
  double minor = std::max(e.minor, e.major / max_aniso);
  double lambda = clampLod(safeLog2(minor), lod, t.levelCount());
  double half_len = 0.5 * std::max(e.major - minor, 0.0);
  glm::dvec2 dir = e.major_dir / glm::dvec2(t.sizes[0]);
  return tapsOnSegment(t, f.coord, dir, half_len, minor, 0.0, lambda, max_aniso / 2);
}

glm::dvec4 cpuHardwareTapEwa(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_eccentricity) {
  Ellipse e = footprintEllipse(f);
  double minor = std::max(e.minor, e.major / max_eccentricity);
  double lambda = clampLod(safeLog2(minor), lod, t.levelCount());
  double half_len = std::max(e.major - minor, 0.0);
  double falloff = e.major > 0 ? 2 / (e.major * e.major) : 0.0;
  glm::dvec2 dir = e.major_dir / glm::dvec2(t.sizes[0]);
  return tapsOnSegment(t, f.coord, dir, half_len, minor, falloff, lambda, max_eccentricity);
}

}  // namespace tf
