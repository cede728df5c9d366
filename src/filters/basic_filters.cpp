// CPU twins of nearest, bilinear, nearest-mip-nearest, linear-mip-nearest and trilinear, and
// cpuFilter, which picks a mode's twin (hwtap-trilinear's and hwtap-line's are trilinear's and line's).
#include "filters/cpu_filters.h"

#include <stdexcept>

#include "shared_types.h"

namespace tf {

glm::dvec4 cpuNearest(const CpuTexture& t, const CpuFootprint& f) { return t.nearest(f.coord, 0); }

glm::dvec4 cpuBilinear(const CpuTexture& t, const CpuFootprint& f) { return t.linear(f.coord, 0); }

glm::dvec4 cpuNearestMipNearest(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod) {
  return t.nearest(f.coord, nearestLevel(clampLod(lodFromLongerEdge(f), lod, t.levelCount())));
}

glm::dvec4 cpuLinearMipNearest(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod) {
  return t.linear(f.coord, nearestLevel(clampLod(lodFromLongerEdge(f), lod, t.levelCount())));
}

glm::dvec4 cpuTrilinear(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod) {
  return mipLinear(t, f.coord, clampLod(lodFromLongerEdge(f), lod, t.levelCount()));
}

glm::dvec4 cpuFilter(const FilterMode& mode, const CpuTexture& texture, const CpuFootprint& f, const LodParams& lod,
                     int max_aniso) {
  switch (mode.kind()) {
    case FilterKind::Nearest: return cpuNearest(texture, f);
    case FilterKind::Bilinear: return cpuBilinear(texture, f);
    case FilterKind::NearestMipNearest: return cpuNearestMipNearest(texture, f, lod);
    case FilterKind::LinearMipNearest: return cpuLinearMipNearest(texture, f, lod);
    case FilterKind::Trilinear:
    case FilterKind::HwTapTrilinear: return cpuTrilinear(texture, f, lod);
    case FilterKind::Aniso: return cpuAniso(texture, f, lod, max_aniso);
    case FilterKind::Line:
    case FilterKind::HwTapLine: return cpuLine(texture, f, lod);
    case FilterKind::Ewa: return cpuEwa(texture, f, lod, EWA_MAX_ECCENTRICITY);
    case FilterKind::Sat:
      if (!texture.sat) texture.sat = std::make_shared<const CpuSat>(buildCpuSat(texture));
      return cpuSat(texture, *texture.sat, f);
    case FilterKind::Bicubic: return cpuBicubic(texture, f);
    case FilterKind::HwTapAniso: return cpuHardwareTapAniso(texture, f, lod, max_aniso);
    case FilterKind::HwTapEwa: return cpuHardwareTapEwa(texture, f, lod, EWA_MAX_ECCENTRICITY);
    case FilterKind::UserShader: break;
  }
  throw std::invalid_argument("cpuFilter: no CPU twin for " + mode.name);
}

}  // namespace tf
