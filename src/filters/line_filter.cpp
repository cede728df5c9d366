// CPU twin of shaders/filters/line.frag.
#include <algorithm>
#include <cmath>

#include "filters/cpu_filters.h"
#include "shared_types.h"

namespace tf {

glm::dvec4 cpuLine(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod) {
  double lx = glm::length(glm::dvec2(f.dx)), ly = glm::length(glm::dvec2(f.dy));
  glm::dvec2 major = lx >= ly ? glm::dvec2(f.dx) : glm::dvec2(f.dy);
  double major_len = std::max(lx, ly);
  double lambda = clampLod(safeLog2(std::min(lx, ly)), lod, t.levelCount());
  double needed = std::ceil(major_len / std::exp2(lambda));
  if (needed > LINE_MAX_PROBES) {
    lambda = clampLod(safeLog2(major_len / LINE_MAX_PROBES) - lod.bias, lod, t.levelCount());
    needed = std::ceil(major_len / std::exp2(lambda));
  }
  int n = int(std::clamp(needed, 1.0, double(LINE_MAX_PROBES)));
  glm::dvec2 axis = major / glm::dvec2(t.sizes[0]);
  return probesAlongAxis(t, f.coord, axis, n, lambda);
}

}  // namespace tf
