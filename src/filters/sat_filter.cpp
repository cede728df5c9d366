// CPU twin of shaders/filters/sat.frag: the same box, corners and wrap terms, over an fp64
// summed-area table built here from level 0 (independent of the device's table).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "filters/cpu_filters.h"
#include "sat_types.h"

namespace tf {

namespace {

struct Terms {
  double w0, w1;
  int p0, p1;
};

int floorDiv(int a, int b) {
  int q = a / b;
  return (a - q * b < 0) ? q - 1 : q;
}

Terms prefixTerms(int x, int size, WrapMode mode) {
  switch (mode) {
    case WrapMode::Repeat: {
      int q = floorDiv(x, size);
      return {double(q), 1.0, size, x - q * size};
    }
    case WrapMode::MirroredRepeat: {
      int q = floorDiv(x, 2 * size);
      int r = x - q * 2 * size;
      if (r <= size) return {double(2 * q), 1.0, size, r};
      return {double(2 * q + 2), -1.0, size, 2 * size - r};
    }
    case WrapMode::ClampToEdge:
      if (x < 0) return {double(x), 0.0, 1, 0};
      if (x <= size) return {1.0, 0.0, x, 0};
      return {double(1 + x - size), double(size - x), size, size - 1};
    case WrapMode::ClampToBorder: return {1.0, 0.0, std::clamp(x, 0, size), 0};
  }
  return {1.0, 0.0, 0, 0};
}

double insideLength(double x, int size, WrapMode mode) {
  return mode == WrapMode::ClampToBorder ? std::clamp(x, 0.0, double(size)) : x;
}

double periodShift(double lo, int size, WrapMode mode) {
  if (mode == WrapMode::Repeat) return std::floor(lo / size) * size;
  if (mode == WrapMode::MirroredRepeat) return std::floor(lo / (2.0 * size)) * (2.0 * size);
  return 0.0;
}

}  // namespace

CpuSat buildCpuSat(const CpuTexture& t) {
  CpuSat sat;
  sat.width = t.sizes[0].x;
  sat.height = t.sizes[0].y;
  sat.entries.assign(size_t(sat.width + 1) * (sat.height + 1), glm::dvec4(0));
  for (int y = 1; y <= sat.height; ++y)
    for (int x = 1; x <= sat.width; ++x)
      sat.entries[size_t(y) * (sat.width + 1) + x] =
          t.levels[0][size_t(y - 1) * sat.width + (x - 1)] + sat.at(x - 1, y) + sat.at(x, y - 1) - sat.at(x - 1, y - 1);
  return sat;
}

glm::dvec4 cpuSat(const CpuTexture& t, const CpuSat& sat, const CpuFootprint& f) {
  const glm::ivec2 size(sat.width, sat.height);
  auto integerCorner = [&](glm::ivec2 c) {
    Terms tx = prefixTerms(c.x, size.x, t.wrap[0]), ty = prefixTerms(c.y, size.y, t.wrap[1]);
    glm::dvec4 sum = tx.w0 * ty.w0 * sat.at(tx.p0, ty.p0) + tx.w0 * ty.w1 * sat.at(tx.p0, ty.p1) +
                     tx.w1 * ty.w0 * sat.at(tx.p1, ty.p0) + tx.w1 * ty.w1 * sat.at(tx.p1, ty.p1);
    double inside = insideLength(c.x, size.x, t.wrap[0]) * insideLength(c.y, size.y, t.wrap[1]);
    return sum + (double(c.x) * double(c.y) - inside) * t.border;
  };
  auto realCorner = [&](glm::dvec2 p) {
    glm::dvec2 base = glm::floor(p), fr = p - base;
    glm::ivec2 i(base);
    return glm::mix(glm::mix(integerCorner(i), integerCorner(i + glm::ivec2(1, 0)), fr.x),
                    glm::mix(integerCorner(i + glm::ivec2(0, 1)), integerCorner(i + glm::ivec2(1, 1)), fr.x), fr.y);
  };
  glm::dvec2 half_extent = glm::clamp(0.5 * (glm::abs(glm::dvec2(f.dx)) + glm::abs(glm::dvec2(f.dy))), glm::dvec2(0.5),
                                      glm::dvec2(SAT_MAX_HALF_EXTENT));
  glm::dvec2 centre = glm::dvec2(f.coord) * glm::dvec2(size);
  glm::dvec2 lo = centre - half_extent, hi = centre + half_extent;
  glm::dvec2 shift(periodShift(lo.x, size.x, t.wrap[0]), periodShift(lo.y, size.y, t.wrap[1]));
  lo -= shift;
  hi -= shift;
  glm::dvec4 sum = realCorner(hi) - realCorner({lo.x, hi.y}) - realCorner({hi.x, lo.y}) + realCorner(lo);
  glm::dvec2 extent = hi - lo;
  return sum / (extent.x * extent.y);
}

}  // namespace tf
