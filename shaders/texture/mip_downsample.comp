#version 460
// Builds mip level l+1 from level l of a 1D, 2D or 3D texture held in a storage buffer (layout
// in include/mip_types.h); one dispatch per level. Each invocation writes one uvec4 of a
// destination row: 4, 2 or 1 texels (8-bit, 16-bit, float).
//
// Weights, per axis (separable), for a source of n texels and destination texel i:
//   n == 1          -> 1 tap, weight 1
//   n even          -> taps 2i, 2i+1, weights 1/2, 1/2
//   n = 2m+1 (odd)  -> taps 2i, 2i+1, 2i+2, weights (m-i)/n, m/n, (i+1)/n (the polyphase box:
//                      every source texel gives m/n of itself in total, so none is lost)
// The weights are integers and each axis is divided by their sum once, so they sum to exactly 1
// in float too: a constant region (white, 65504) stays exactly constant.
//
// Values averaged: unorm channels in code units (sums of 2 and 4 texels are exact), sRGB colour
// in linear light (alpha in code units), half and float as they are. 8- and 16-bit results are
// rounded to nearest. sRGB is decoded and encoded with polynomials (see srgbDecode/srgbEncode):
// pow() or a table lookup per channel costs more than the memory traffic on lavapipe.
#extension GL_GOOGLE_include_directive : require
#include "mip_types.h"
#include "mip_layout.glsl"

// IEC 61966-2-1 decode of an 8-bit code: exact below the linear/power threshold (codes 0..10),
// a degree-9 minimax polynomial in c = code/255 above it (relative error < 5e-6 in float, about
// 5e-4 of an output code unit), exact for 255.
vec3 srgbDecode(uvec3 code) {
  vec3 c = vec3(code) * (1.0 / 255.0);
  vec3 p = vec3(0.2857116804040334);
  p = p * c - 1.3392576235383422;
  p = p * c + 2.7094825516940726;
  p = p * c - 3.1465977233907534;
  p = p * c + 2.3998365537166193;
  p = p * c - 1.3938172104817257;
  p = p * c + 0.9758302359536408;
  p = p * c + 0.4718953365064931;
  p = p * c + 0.03608218697406712;
  p = p * c + 0.000838106131215265;
  vec3 linear = c * (1.0 / 12.92);
  p = mix(linear, p, greaterThan(code, uvec3(10u)));
  return mix(p, vec3(1.0), equal(code, uvec3(255u)));
}

// The encode to 8-bit codes, rounded to nearest: exact below 0.0031308, above it a degree-5
// minimax polynomial in L^(1/8) (three square roots), within 1e-4 of a code unit.
uvec3 srgbEncode(vec3 l) {
  l = clamp(l, 0.0, 1.0);
  vec3 u = sqrt(sqrt(sqrt(l)));
  vec3 p = vec3(-0.034178434522466425);
  p = p * u + 0.31347696191460483;
  p = p * u + 0.9086172012867327;
  p = p * u - 0.1624981387020807;
  p = p * u + 0.03277963824376934;
  p = p * u - 0.058197347793861154;
  p = mix(l * 12.92, p, greaterThan(l, vec3(0.0031308)));
  return uvec3(ivec3(clamp(p, 0.0, 1.0) * 255.0 + 0.5));
}

// Texel t (0 .. kTexelsPerVec-1) of a uvec4, as the value averaged.
vec4 decodeTexel(uvec4 v, uint t) {
  if (kEncoding == TEXEL_RGBA32F) return uintBitsToFloat(v);
  if (kEncoding == TEXEL_RGBA16F)
    return vec4(unpackHalf2x16(v[2u * t]), unpackHalf2x16(v[2u * t + 1u]));
  if (kEncoding == TEXEL_RGBA16_UNORM) {
    uint a = v[2u * t], b = v[2u * t + 1u];
    return vec4(uvec4(a & 0xffffu, a >> 16, b & 0xffffu, b >> 16));
  }
  uint w = v[t];
  uvec4 bytes = uvec4(w & 0xffu, (w >> 8) & 0xffu, (w >> 16) & 0xffu, w >> 24);
  if (kEncoding == TEXEL_RGBA8_SRGB) return vec4(srgbDecode(bytes.rgb), float(bytes.a));
  return vec4(bytes);
}

// Writes texel t of the destination uvec4.
void encodeTexel(inout uvec4 v, uint t, vec4 x) {
  if (kEncoding == TEXEL_RGBA32F) {
    v = floatBitsToUint(x);
  } else if (kEncoding == TEXEL_RGBA16F) {
    v[2u * t] = packHalf2x16(x.rg);
    v[2u * t + 1u] = packHalf2x16(x.ba);
  } else if (kEncoding == TEXEL_RGBA16_UNORM) {
    uvec4 c = uvec4(ivec4(clamp(x, 0.0, 65535.0) + 0.5));
    v[2u * t] = c.r | (c.g << 16);
    v[2u * t + 1u] = c.b | (c.a << 16);
  } else {
    uvec4 c = kEncoding == TEXEL_RGBA8_SRGB ? uvec4(srgbEncode(x.rgb), uint(ivec4(clamp(x.a, 0.0, 255.0) + 0.5)))
                                            : uvec4(ivec4(clamp(x, 0.0, 255.0) + 0.5));
    v[t] = c.r | (c.g << 8) | (c.b << 16) | (c.a << 24);
  }
}

struct AxisTaps {
  uint first;     // first source texel
  uint count;     // 1, 2 or 3
  vec3 weight;    // integer weights
  float divisor;  // their sum
};

AxisTaps axisTaps(uint n, uint i) {
  AxisTaps t;
  if (n == 1u) {
    t.first = 0u;
    t.count = 1u;
    t.weight = vec3(1.0, 0.0, 0.0);
    t.divisor = 1.0;
  } else if ((n & 1u) == 0u) {
    t.first = 2u * i;
    t.count = 2u;
    t.weight = vec3(1.0, 1.0, 0.0);
    t.divisor = 2.0;
  } else {
    uint m = n >> 1;
    t.first = 2u * i;
    t.count = 3u;
    t.weight = vec3(float(m - i), float(m), float(i + 1u));
    t.divisor = float(n);
  }
  return t;
}

// Source texel s (0 .. 3 * kTexelsPerVec - 1) of the span held in a, b, c.
vec4 spanTexel(uvec4 a, uvec4 b, uvec4 c, uint s) {
  uint v = s / kTexelsPerVec, t = s % kTexelsPerVec;
  return decodeTexel(v == 0u ? a : v == 1u ? b : c, t);
}

// Output texel t of this invocation's uvec4, filtered along x from the span a, b, c.
vec4 rowTexel(uvec4 a, uvec4 b, uvec4 c, uint chunk, uint t) {
  const uint n = pc.src_size.x;
  if (kOddX) {
    const uint m = n >> 1;
    const uint i = chunk * kTexelsPerVec + t;  // destination texel; past m only in the row's padding
    return (float(m - min(i, m)) * spanTexel(a, b, c, 2u * t) + float(m) * spanTexel(a, b, c, 2u * t + 1u) +
            float(i + 1u) * spanTexel(a, b, c, 2u * t + 2u)) /
           float(n);
  }
  const vec4 first = spanTexel(a, b, c, 2u * t);
  return n == 1u ? first : (first + spanTexel(a, b, c, 2u * t + 1u)) * 0.5;
}

// The texels of a uvec4 are spelled out (t = 0..3 under kTexelsPerVec) rather than looped over, so
// every index is a constant and nothing lands in scratch memory.
void main() {
  uint chunk, y, z;
  if (!mipInvocation(chunk, y, z)) return;
  const AxisTaps ty = axisTaps(pc.src_size.y, y);
  const AxisTaps tz = axisTaps(pc.src_size.z, z);
  const int v0 = int(2u * chunk);  // the span's first source uvec4

  vec4 s0 = vec4(0.0), s1 = vec4(0.0), s2 = vec4(0.0), s3 = vec4(0.0);
  for (uint k = 0u; k < tz.count; ++k) {
    vec4 p0 = vec4(0.0), p1 = vec4(0.0), p2 = vec4(0.0), p3 = vec4(0.0);
    for (uint j = 0u; j < ty.count; ++j) {
      const uint sz = tz.first + k, sy = ty.first + j;
      const uvec4 a = src[srcIndex(sz, sy, v0)];
      const uvec4 b = src[srcIndex(sz, sy, v0 + 1)];
      const uvec4 c = kOddX ? src[srcIndex(sz, sy, v0 + 2)] : uvec4(0u);
      const float w = ty.weight[j];
      p0 += w * rowTexel(a, b, c, chunk, 0u);
      if (kTexelsPerVec > 1u) p1 += w * rowTexel(a, b, c, chunk, 1u);
      if (kTexelsPerVec > 2u) {
        p2 += w * rowTexel(a, b, c, chunk, 2u);
        p3 += w * rowTexel(a, b, c, chunk, 3u);
      }
    }
    const float w = tz.weight[k];
    s0 += w * (p0 / ty.divisor);
    s1 += w * (p1 / ty.divisor);
    s2 += w * (p2 / ty.divisor);
    s3 += w * (p3 / ty.divisor);
  }
  uvec4 packed = uvec4(0u);
  encodeTexel(packed, 0u, s0 / tz.divisor);
  if (kTexelsPerVec > 1u) encodeTexel(packed, 1u, s1 / tz.divisor);
  if (kTexelsPerVec > 2u) {
    encodeTexel(packed, 2u, s2 / tz.divisor);
    encodeTexel(packed, 3u, s3 / tz.divisor);
  }
  dst[dstIndex(z, y, chunk)] = packed;
}
