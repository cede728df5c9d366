// The per-draw parameters of the ground-truth pass (shaders/eval/reference.frag), shared by C++
// (src/eval/reference.cpp) and GLSL: its push block ReferencePush, so one pipeline serves every
// pass and band. strataAlong is the shader's, and the host's when it plans the draws.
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

// Strata per axis at most: the shader's per-stratum seed (row * 4096 + column) is unique below it.
#define REFERENCE_MAX_AXIS 4095

// The pass's push constants (in place of DrawPush; object_index first, where scene.vert reads it).
struct ReferencePush {
  uint object_index;  // set per object by the renderer
  uint pass_index;    // 0 .. REFERENCE_PASSES-1: which sub-stratum of each stratum
  uint band;          // this draw takes the stratum rows j = band (mod bands)
  uint bands;
  uint min_axis;  // strata per axis at least (1 .. REFERENCE_MAX_AXIS)
  uint max_axis;  // strata per axis at most (min_axis .. REFERENCE_MAX_AXIS)
  float density;  // strata per texel along an edge of the pre-image
};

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
