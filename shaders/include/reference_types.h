// The per-draw parameters of the ground-truth pass (shaders/eval/reference.frag), shared by C++
// (src/eval/reference.cpp) and GLSL. They travel in DrawPush's three parameter slots, so one
// pipeline serves every pass and band:
//   param0 = pass (0..REFERENCE_PASSES-1) | band << 2
//   param1 = band count
//   param2 = min samples per axis | max samples per axis << 8 | density in 1/16 per texel << 20
// strataAlong is the shader's, and the host's when it plans the draws.
#ifndef TEXFILTER_REFERENCE_TYPES_H
#define TEXFILTER_REFERENCE_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
#include <algorithm>
#include <cmath>
namespace tf::gpu {
using std::ceil;
using std::isnan;
using std::max;
#endif

// Each stratum of a pixel's K-sample grid is split into 2x2 sub-strata; pass p takes one of them
// (a random one per stratum), so pass 0 alone is a stratified estimate with K samples and the
// four passes together one with 4K.
#define REFERENCE_PASSES 4

#define REFERENCE_MIN_AXIS_BITS 8   // 1..255 samples per axis at least
#define REFERENCE_MAX_AXIS_BITS 12  // 1..4095 samples per axis at most
#define REFERENCE_DENSITY_SHIFT 20  // 12 bits: 1/16 .. 255.9 samples per texel along an edge
#define REFERENCE_DENSITY_SCALE 16.0

// Strata along an edge of `texels` texels of the pre-image: texels * density, within [lo, hi].
SHARED_FUNCTION int strataAlong(float texels, int lo, int hi, float density) {
  float want = texels * density;
  if (isnan(want)) return lo;
  if (!(want < float(hi))) return hi;
  return max(lo, int(ceil(want)));
}

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
