// CPU twin of shaders/filters/ewa.frag.
#include <algorithm>
#include <cmath>

#include "filters/cpu_filters.h"
#include "shared_types.h"

namespace tf {

namespace {

struct EwaSetup {
  double A, B, C;
  glm::ivec2 lo, hi;
  glm::dvec2 st;
  int texels() const { return (hi.x - lo.x + 1) * (hi.y - lo.y + 1); }
};

EwaSetup ewaSetup(const CpuTexture& t, glm::dvec2 coord, glm::dvec2 d0, glm::dvec2 d1, int level) {
  glm::dvec2 size(t.sizes[level]);
  EwaSetup s;
  s.st = coord * size - 0.5;
  d0 *= size;
  d1 *= size;
  double A = d0.y * d0.y + d1.y * d1.y + 1, B = -2 * (d0.x * d0.y + d1.x * d1.y), C = d0.x * d0.x + d1.x * d1.x + 1;
  double inv_f = 1 / (A * C - B * B * 0.25);
  s.A = A * inv_f;
  s.B = B * inv_f;
  s.C = C * inv_f;
  double det = -s.B * s.B + 4 * s.A * s.C;
  double inv_det = 1 / det;
  glm::dvec2 extent = 2.0 * inv_det * glm::sqrt(glm::dvec2(det * s.C, s.A * det));
  s.lo = glm::ivec2(glm::ceil(s.st - extent));
  s.hi = glm::ivec2(glm::floor(s.st + extent));
  return s;
}

glm::dvec4 ewaLevel(const CpuTexture& t, const EwaSetup& s, int level) {
  glm::dvec4 sum(0);
  double weights = 0;
  for (int y = s.lo.y; y <= s.hi.y; ++y) {
    double tt = y - s.st.y;
    for (int x = s.lo.x; x <= s.hi.x; ++x) {
      double ss = x - s.st.x;
      double r2 = s.A * ss * ss + s.B * ss * tt + s.C * tt * tt;
      if (r2 < 1) {
        double w = std::exp(-2 * r2) - std::exp(-2.0);
        sum += w * t.fetch({x, y, 0}, level);
        weights += w;
      }
    }
  }
  return weights > 0 ? sum / weights : t.fetch(glm::ivec3(glm::round(s.st), 0), level);
}

}  // namespace

glm::dvec4 cpuEwa(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_eccentricity) {
  glm::dvec2 size0(t.sizes[0]);
  glm::dvec2 d0 = glm::dvec2(f.dx) / size0, d1 = glm::dvec2(f.dy) / size0;
  if (glm::dot(d0, d0) < glm::dot(d1, d1)) std::swap(d0, d1);
  double major = glm::length(d0 * size0), minor = glm::length(d1 * size0);
  if (minor * max_eccentricity < major && minor > 0) {
    double scale = major / (minor * max_eccentricity);
    d1 *= scale;
    minor *= scale;
  }
  if (minor == 0) {
    if (major == 0) return t.linear(f.coord, 0);
    d1 = glm::dvec2(-d0.y, d0.x) / double(max_eccentricity);
    minor = major / max_eccentricity;
  }
  double lambda = clampLod(safeLog2(minor), lod, t.levelCount());
  int last = t.levelCount() - 1;
  int lo = int(std::floor(lambda));
  glm::dvec2 coord(f.coord);
  EwaSetup s0 = ewaSetup(t, coord, d0, d1, lo);
  while (s0.texels() > EWA_MAX_TEXELS && lo < last) {
    ++lo;
    lambda = lo;
    s0 = ewaSetup(t, coord, d0, d1, lo);
  }
  if (s0.texels() > EWA_MAX_TEXELS) return t.fetch({0, 0, 0}, last);
  int hi = std::min(lo + 1, last);
  double frac = lambda - lo;
  glm::dvec4 c = ewaLevel(t, s0, lo);
  if (frac > 0 && hi != lo) {
    EwaSetup s1 = ewaSetup(t, coord, d0, d1, hi);
    if (s1.texels() <= EWA_MAX_TEXELS) c = glm::mix(c, ewaLevel(t, s1, hi), frac);
  }
  return c;
}

}  // namespace tf
