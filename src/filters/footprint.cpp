// Footprint formulas shared by the CPU twins.
#include "filters/footprint.h"

#include <algorithm>
#include <cmath>

#include "shared_types.h"

namespace tf {

LodParams lodParamsOf(const SamplerDesc& sampler) { return {sampler.lod_bias, sampler.min_lod, sampler.max_lod}; }

double safeLog2(double x) {
  if (std::isnan(x) || x <= SAFE_LOG2_MIN) return std::log2(SAFE_LOG2_MIN);
  return std::log2(std::min(x, SAFE_LOG2_MAX));
}

double safeDivisor(double x) { return std::max(x, SAFE_DIVISOR_MIN); }

double clampLod(double lambda, const LodParams& lod, int level_count) {
  lambda = std::clamp(lambda + lod.bias, lod.min, lod.max);
  return std::clamp(lambda, 0.0, double(level_count - 1));
}

double lodFromLongerEdge(const CpuFootprint& f) { return safeLog2(std::max(glm::length(f.dx), glm::length(f.dy))); }
double lodFromShorterEdge(const CpuFootprint& f) { return safeLog2(std::min(glm::length(f.dx), glm::length(f.dy))); }

int nearestLevel(double lambda) { return lambda <= 0.5 ? 0 : int(std::ceil(lambda + 0.5)) - 1; }

glm::dvec4 mipLinear(const CpuTexture& texture, glm::dvec3 coord, double lambda) {
  int lo = int(std::floor(lambda));
  int hi = std::min(lo + 1, texture.levelCount() - 1);
  double t = lambda - lo;
  glm::dvec4 a = texture.linear(coord, lo);
  if (t == 0 || hi == lo) return a;
  return glm::mix(a, texture.linear(coord, hi), t);
}

glm::dvec4 probesAlongAxis(const CpuTexture& texture, glm::dvec3 coord, glm::dvec2 axis, int n, double lambda) {
  glm::dvec4 sum(0);
  for (int k = 0; k < n; ++k) {
    double s = (k + 0.5) / n - 0.5;
    sum += mipLinear(texture, coord + glm::dvec3(axis * s, 0.0), lambda);
  }
  return sum / double(n);
}

Ellipse footprintEllipse(const CpuFootprint& f) {
  glm::dvec2 a(f.dx), b(f.dy);
  double m00 = a.x * a.x + b.x * b.x, m01 = a.x * a.y + b.x * b.y, m11 = a.y * a.y + b.y * b.y;
  double half_trace = 0.5 * (m00 + m11);
  double disc = std::sqrt(std::max(0.25 * (m00 - m11) * (m00 - m11) + m01 * m01, 0.0));
  double l1 = half_trace + disc;
  double det = std::abs(a.x * b.y - a.y * b.x);
  Ellipse e;
  e.major = std::sqrt(std::max(l1, 0.0));
  e.minor = e.major > 0 ? det / e.major : 0;
  glm::dvec2 v1(m01, l1 - m00), v2(l1 - m11, m01);
  glm::dvec2 v = glm::dot(v1, v1) >= glm::dot(v2, v2) ? v1 : v2;
  e.major_dir = glm::dot(v, v) > 0 ? glm::normalize(v) : glm::dvec2(1, 0);
  return e;
}

}  // namespace tf
