#version 460
// The copy floor of a mip chain build (texfilter bench-build): the same dispatches, bindings and
// bytes as mip_downsample.comp (every source uvec4 a destination uvec4 depends on read, every
// destination uvec4 written once) with no decoding or filtering: the raw words are XORed. The
// compute chain is measured against it (target: no more than 2x).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
#include "mip_types.h"
#include "mip_layout.glsl"

void main() {
  uint chunk, y, z;
  if (!mipInvocation(chunk, y, z)) return;
  const uint y0 = kTapsY == 1u ? 0u : 2u * y, z0 = kTapsZ == 1u ? 0u : 2u * z;
  const int v0 = int(2u * chunk);
  uvec4 bits = uvec4(0u);
  for (uint k = 0u; k < kTapsZ; ++k)
    for (uint j = 0u; j < kTapsY; ++j) {
      bits ^= srcVec(z0 + k, y0 + j, v0);
      if (kTapsX > 1u) bits ^= srcVec(z0 + k, y0 + j, v0 + 1);
      if (kTapsX > 2u) bits ^= srcVec(z0 + k, y0 + j, v0 + 2);
    }
  dst[dstIndex(z, y, chunk)] = bits;
}
