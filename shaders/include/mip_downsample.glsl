// The body shared by the mip_downsample_{1d,2d,3d}.comp entry points: one destination texel of
// level l+1 from level l. Each entry point defines `uvec4 fetchSource(ivec3 p)` (a texelFetch of
// its UINT view of level l) before including this file.
//
// Weights, per axis, for a source of n texels (separable):
//   n == 1          -> 1 tap, weight 1
//   n even          -> taps 2i, 2i+1, weights 1/2, 1/2
//   n = 2m+1 (odd)  -> taps 2i, 2i+1, 2i+2, weights (m-i)/n, m/n, (i+1)/n (the polyphase box: every
//                      source texel gives m/n of itself in total, so no texel is lost)
// The weights are kept as integers and each axis is divided by its integer sum once, so the
// weights sum to exactly 1 in float too: a constant region (white, 65504) stays exactly constant.
#ifndef TEXFILTER_MIP_DOWNSAMPLE_GLSL
#define TEXFILTER_MIP_DOWNSAMPLE_GLSL

#include "color.glsl"

layout(constant_id = SPEC_MIP_ENCODING) const uint kEncoding = TEXEL_RGBA8_UNORM;
layout(push_constant) uniform Push { MipPush pc; };

// The value that is averaged: unorm channels in code units (0..255 or 0..65535, so sums of two
// or four texels are exact), sRGB colour in linear light [0,1] (alpha in code units), floats as they are.
vec4 decodeStored(uvec4 t) {
  if (kEncoding == TEXEL_RGBA8_UNORM || kEncoding == TEXEL_RGBA16_UNORM) return vec4(t);
  if (kEncoding == TEXEL_RGBA8_SRGB) return vec4(srgbToLinear(vec3(t.rgb) / 255.0), float(t.a));
  if (kEncoding == TEXEL_RGBA16F)
    return vec4(unpackHalf2x16(t.x | (t.y << 16)), unpackHalf2x16(t.z | (t.w << 16)));
  return uintBitsToFloat(t);
}

// Back to the stored bits, rounding 8- and 16-bit channels to nearest.
uvec4 encodeStored(vec4 v) {
  if (kEncoding == TEXEL_RGBA8_UNORM) return uvec4(clamp(v, 0.0, 255.0) + 0.5);
  if (kEncoding == TEXEL_RGBA16_UNORM) return uvec4(clamp(v, 0.0, 65535.0) + 0.5);
  if (kEncoding == TEXEL_RGBA8_SRGB)
    return uvec4(uvec3(linearToSrgb(v.rgb) * 255.0 + 0.5), uint(clamp(v.a, 0.0, 255.0) + 0.5));
  if (kEncoding == TEXEL_RGBA16F) {
    uint rg = packHalf2x16(v.rg), ba = packHalf2x16(v.ba);
    return uvec4(rg & 0xffffu, rg >> 16, ba & 0xffffu, ba >> 16);
  }
  return floatBitsToUint(v);
}

struct AxisTaps {
  int first;      // first source texel
  uint count;     // 1, 2 or 3
  vec3 weight;    // integer weights
  float divisor;  // their sum
};

AxisTaps axisTaps(uint n, uint i) {
  AxisTaps t;
  if (n == 1u) {
    t.first = 0;
    t.count = 1u;
    t.weight = vec3(1.0, 0.0, 0.0);
    t.divisor = 1.0;
  } else if ((n & 1u) == 0u) {
    t.first = int(2u * i);
    t.count = 2u;
    t.weight = vec3(1.0, 1.0, 0.0);
    t.divisor = 2.0;
  } else {
    uint m = n >> 1;
    t.first = int(2u * i);
    t.count = 3u;
    t.weight = vec3(float(m - i), float(m), float(i + 1u));
    t.divisor = float(n);
  }
  return t;
}

vec4 downsample(uvec3 d) {
  AxisTaps tx = axisTaps(pc.src_size.x, d.x);
  AxisTaps ty = axisTaps(pc.src_size.y, d.y);
  AxisTaps tz = axisTaps(pc.src_size.z, d.z);
  vec4 sum = vec4(0.0);
  for (uint k = 0u; k < tz.count; ++k) {
    vec4 plane = vec4(0.0);
    for (uint j = 0u; j < ty.count; ++j) {
      vec4 row = vec4(0.0);
      for (uint i = 0u; i < tx.count; ++i)
        row += tx.weight[i] * decodeStored(fetchSource(ivec3(tx.first + int(i), ty.first + int(j), tz.first + int(k))));
      plane += ty.weight[j] * (row / tx.divisor);
    }
    sum += tz.weight[k] * (plane / ty.divisor);
  }
  return sum / tz.divisor;
}

#endif
