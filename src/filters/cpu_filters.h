// The CPU twins of the custom filter modes (one file per mode family, the same formulas as
// shaders/filters/*.frag), used by the tests to check the fragment shaders pixel by pixel.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "filters/cpu_texture.h"
#include "filters/footprint.h"
#include "scene/filter_registry.h"

namespace tf {

// `max_aniso`: N of aniso-N (or the scene's max_anisotropy for plain `aniso`); ewa's
// eccentricity clamp is 16.
glm::dvec4 cpuFilter(const FilterMode& mode, const CpuTexture& texture, const CpuFootprint& footprint,
                     const LodParams& lod, int max_aniso);

glm::dvec4 cpuNearest(const CpuTexture& t, const CpuFootprint& f);
glm::dvec4 cpuBilinear(const CpuTexture& t, const CpuFootprint& f);
glm::dvec4 cpuNearestMipNearest(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod);
glm::dvec4 cpuLinearMipNearest(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod);
glm::dvec4 cpuTrilinear(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod);
glm::dvec4 cpuAniso(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_aniso);
glm::dvec4 cpuLine(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod);
// The fp64 summed-area table of level 0 the `sat` twin reads: entry (x, y) = sum of texels
// [0, x) x [0, y), linear values.
struct CpuSat {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec4> entries;  // (width + 1) x (height + 1)
  glm::dvec4 at(int x, int y) const { return entries[size_t(y) * (width + 1) + x]; }
};
CpuSat buildCpuSat(const CpuTexture& t);
glm::dvec4 cpuSat(const CpuTexture& t, const CpuSat& sat, const CpuFootprint& f);

glm::dvec4 cpuBicubic(const CpuTexture& t, const CpuFootprint& f);

glm::dvec4 cpuEwa(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_eccentricity);

// hwtap-aniso-N (Feline placement) and hwtap-ewa with exact trilinear probes; the probe count
// of hwtap-aniso-N for an ellipse with these singular values (1 for a circle).
int hardwareTapAnisoProbeCount(double major, double minor, int max_aniso);
glm::dvec4 cpuHardwareTapAniso(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_aniso);
glm::dvec4 cpuHardwareTapEwa(const CpuTexture& t, const CpuFootprint& f, const LodParams& lod, int max_eccentricity);

}  // namespace tf
