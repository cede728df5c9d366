// CPU twin of shaders/include/footprint.glsl: level of detail, nearest level, the two-level
// blend, and the footprint's ellipse, in double precision.
#pragma once

#include <glm/glm.hpp>

#include "filters/cpu_texture.h"
#include "scene/scene.h"

namespace tf {

struct CpuFootprint {
  glm::dvec3 coord{0};  // normalized texture coordinate
  glm::dvec3 dx{0};     // d coord / d x_screen, in texels of level 0
  glm::dvec3 dy{0};
};

struct LodParams {
  double bias = 0;
  double min = 0;
  double max = 1000;
};

// The scene's level-of-detail bias and clamps (sampler.lod_bias, min_lod, max_lod).
LodParams lodParamsOf(const SamplerDesc& sampler);

double safeLog2(double x);
double safeDivisor(double x);  // x, at least SAFE_DIVISOR_MIN
double clampLod(double lambda, const LodParams& lod, int level_count);
double lodFromLongerEdge(const CpuFootprint& f);
double lodFromShorterEdge(const CpuFootprint& f);
int nearestLevel(double lambda);
glm::dvec4 mipLinear(const CpuTexture& texture, glm::dvec3 coord, double lambda);
// The mean of n trilinear probes at level lambda spread evenly over `axis` (normalized units)
// around coord, at offsets ((k + 0.5) / n - 0.5) * axis: aniso's and line's kernel.
glm::dvec4 probesAlongAxis(const CpuTexture& texture, glm::dvec3 coord, glm::dvec2 axis, int n, double lambda);

struct Ellipse {
  glm::dvec2 major_dir{1, 0};
  double major = 0;
  double minor = 0;
};
Ellipse footprintEllipse(const CpuFootprint& f);

}  // namespace tf
