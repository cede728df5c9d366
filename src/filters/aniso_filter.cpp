// CPU twin of shaders/filters/aniso.frag.
#include <algorithm>
#include <cmath>

#include "filters/cpu_filters.h"

namespace tf {

glm::dvec4 cpuAniso(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_aniso) {
  Ellipse e = footprintEllipse(f);
  double minor = std::max(e.minor, e.major / max_aniso);
  double lambda = clampLod(safeLog2(minor), lod, t.levelCount());
  int n = int(std::clamp(std::ceil(e.major / safeDivisor(minor)), 1.0, double(max_aniso)));
  glm::dvec2 axis = e.major_dir * e.major / glm::dvec2(t.sizes[0]);
  return probesAlongAxis(t, f.coord, axis, n, lambda);
}

}  // namespace tf
