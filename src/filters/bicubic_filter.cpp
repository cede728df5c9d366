// CPU twin of `bicubic` (shaders/filters/bicubic.frag): the uniform cubic B-spline of level 0.
#include <cmath>

#include "filters/cpu_filters.h"

namespace tf {

namespace {

// The weights of the texels at offsets -1, 0, 1, 2 from floor(p), t = fract(p).
glm::dvec4 bsplineWeights(double t) {
  double s = 1.0 - t;
  return glm::dvec4(s * s * s, 4.0 - 6.0 * t * t + 3.0 * t * t * t, 4.0 - 6.0 * s * s + 3.0 * s * s * s, t * t * t) /
         6.0;
}

}  // namespace

glm::dvec4 cpuBicubic(const CpuTexture& t, const CpuFootprint& f) {
  const glm::dvec2 p = glm::dvec2(f.coord) * glm::dvec2(t.sizes[0]) - 0.5;
  const glm::dvec2 i = glm::floor(p);
  const glm::dvec4 wx = bsplineWeights(p.x - i.x), wy = bsplineWeights(p.y - i.y);
  glm::dvec4 sum(0.0);
  for (int y = 0; y < 4; ++y) {
    glm::dvec4 row(0.0);
    for (int x = 0; x < 4; ++x) row += wx[x] * t.fetch(glm::ivec3(int(i.x) + x - 1, int(i.y) + y - 1, 0), 0);
    sum += wy[y] * row;
  }
  return sum;
}

}  // namespace tf
