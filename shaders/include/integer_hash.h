// Chris Wellons' "lowbias32" integer hash, written once for C++ and GLSL: the procedural patterns
// (procedural_patterns.glsl) and their CPU twins (src/texture/procedural_reference.cpp), the
// reaction-diffusion seed (src/texture/reaction_diffusion.cpp) and the ground truth's strata
// (shaders/include/reference_pixel.glsl). Good avalanche, cheap, exact on every device.
#ifndef TEXFILTER_INTEGER_HASH_H
#define TEXFILTER_INTEGER_HASH_H

#include "shared_types.h"

#ifdef __cplusplus
namespace tf::gpu {
#endif

SHARED_FUNCTION uint lowbias32(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
