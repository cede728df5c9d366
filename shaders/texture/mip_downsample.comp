#version 460
// Builds mip level l+1 from level l of a 1D, 2D or 3D texture held in a buffer (layout in
// include/mip_types.h; read through a uniform texel buffer view, written as a storage buffer);
// one dispatch per level. Each invocation writes one uvec4 of a destination row: 4, 2 or 1 texels
// (8-bit, 16-bit, float).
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
// rounded to nearest (half up). sRGB is decoded and encoded with polynomials (srgbDecode,
// srgbEncode): pow() or a table lookup per channel costs more than the memory traffic on
// lavapipe. Linear RGBA8 levels with no odd axis take an exact integer path (packedAverage).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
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

// The first source texel of destination texel i along an axis with `taps` taps.
uint firstTap(uint taps, uint i) { return taps == 1u ? 0u : 2u * i; }

// Source texel s (0 .. 3 * kTexelsPerVec - 1) of the span held in a, b, c.
vec4 spanTexel(uvec4 a, uvec4 b, uvec4 c, uint s) {
  uint v = s / kTexelsPerVec, t = s % kTexelsPerVec;
  return decodeTexel(v == 0u ? a : v == 1u ? b : c, t);
}

// Output texel t of this invocation's uvec4, filtered along x from the span a, b, c.
vec4 rowTexel(uvec4 a, uvec4 b, uvec4 c, uint chunk, uint t) {
  if (kTapsX == 1u) return spanTexel(a, b, c, 0u);
  if (kTapsX == 2u) return (spanTexel(a, b, c, 2u * t) + spanTexel(a, b, c, 2u * t + 1u)) * 0.5;
  const uint n = pc.src_size.x, m = n >> 1;
  const uint i = chunk * kTexelsPerVec + t;  // destination texel; past m only in the row's padding
  return (float(m - min(i, m)) * spanTexel(a, b, c, 2u * t) + float(m) * spanTexel(a, b, c, 2u * t + 1u) +
          float(i + 1u) * spanTexel(a, b, c, 2u * t + 2u)) /
         float(n);
}

// Tap `tap` of destination texel i along an axis of n source texels with `taps` taps, weighted:
// the odd axis' integer weights (m-i, m, i+1); 1 otherwise.
vec4 weighted(uint taps, uint n, uint i, uint tap, vec4 v) {
  if (taps != 3u) return v;
  const uint m = n >> 1;
  return (tap == 0u ? float(m - i) : tap == 1u ? float(m) : float(i + 1u)) * v;
}

// The weighted sum over an axis' taps, normalized: / n on an odd axis (exact: integer weights and
// one correctly rounded division), * 1/2 on an even one.
vec4 normalized(uint taps, uint n, vec4 v) { return taps == 3u ? v / float(n) : taps == 2u ? v * 0.5 : v; }

// Linear RGBA8 without a 3-tap axis: every output is the plain average of 1, 2, 4 or 8 texels,
// computed exactly on packed bytes (two channels per 16-bit half of a word: 8 x 255 fits) and
// rounded half up, as floor(x + 0.5) of the float path would.
const bool kPackedAverage = kEncoding == TEXEL_RGBA8_UNORM && kTapsX != 3u && kTapsY != 3u && kTapsZ != 3u;
const uint kAveraged = kTapsX * kTapsY * kTapsZ;
const uint kAverageShift = kAveraged == 8u ? 3u : kAveraged == 4u ? 2u : kAveraged == 2u ? 1u : 0u;

uint spanWord(uvec4 a, uvec4 b, uint s) { return s < 4u ? a[s] : b[s - 4u]; }

uvec4 packedAverage(uint chunk, uint y0, uint z0) {
  uvec4 lo = uvec4(0u), hi = uvec4(0u);
  const uint m = 0x00ff00ffu;
  for (uint k = 0u; k < kTapsZ; ++k)
    for (uint j = 0u; j < kTapsY; ++j) {
      const uvec4 a = srcVec(z0 + k, y0 + j, int(2u * chunk));
      const uvec4 b = kTapsX > 1u ? srcVec(z0 + k, y0 + j, int(2u * chunk) + 1) : uvec4(0u);
      for (uint t = 0u; t < 4u; ++t)
        for (uint i = 0u; i < kTapsX; ++i) {
          const uint w = spanWord(a, b, kTapsX == 1u ? 0u : 2u * t + i);
          lo[t] += w & m;
          hi[t] += (w >> 8) & m;
        }
    }
  const uint half_ = (kAveraged >> 1) * 0x00010001u;
  return (((lo + half_) >> kAverageShift) & m) | ((((hi + half_) >> kAverageShift) & m) << 8);
}

// Every loop bound is a specialization constant and the texels of a uvec4 are spelled out
// (t = 0..3 under kTexelsPerVec), so the whole filter unrolls and every index is a constant.
void main() {
  uint chunk, y, z;
  if (!mipInvocation(chunk, y, z)) return;
  const int v0 = int(2u * chunk);  // the span's first source uvec4
  const uint y0 = firstTap(kTapsY, y), z0 = firstTap(kTapsZ, z);
  if (kPackedAverage) {
    dst[dstIndex(z, y, chunk)] = packedAverage(chunk, y0, z0);
    return;
  }

  vec4 s0 = vec4(0.0), s1 = vec4(0.0), s2 = vec4(0.0), s3 = vec4(0.0);
  for (uint k = 0u; k < kTapsZ; ++k) {
    vec4 p0 = vec4(0.0), p1 = vec4(0.0), p2 = vec4(0.0), p3 = vec4(0.0);
    for (uint j = 0u; j < kTapsY; ++j) {
      const uvec4 a = srcVec(z0 + k, y0 + j, v0);
      const uvec4 b = kTapsX > 1u ? srcVec(z0 + k, y0 + j, v0 + 1) : uvec4(0u);
      const uvec4 c = kTapsX > 2u ? srcVec(z0 + k, y0 + j, v0 + 2) : uvec4(0u);
      p0 += weighted(kTapsY, pc.src_size.y, y, j, rowTexel(a, b, c, chunk, 0u));
      if (kTexelsPerVec > 1u) p1 += weighted(kTapsY, pc.src_size.y, y, j, rowTexel(a, b, c, chunk, 1u));
      if (kTexelsPerVec > 2u) {
        p2 += weighted(kTapsY, pc.src_size.y, y, j, rowTexel(a, b, c, chunk, 2u));
        p3 += weighted(kTapsY, pc.src_size.y, y, j, rowTexel(a, b, c, chunk, 3u));
      }
    }
    s0 += weighted(kTapsZ, pc.src_size.z, z, k, normalized(kTapsY, pc.src_size.y, p0));
    s1 += weighted(kTapsZ, pc.src_size.z, z, k, normalized(kTapsY, pc.src_size.y, p1));
    s2 += weighted(kTapsZ, pc.src_size.z, z, k, normalized(kTapsY, pc.src_size.y, p2));
    s3 += weighted(kTapsZ, pc.src_size.z, z, k, normalized(kTapsY, pc.src_size.y, p3));
  }
  uvec4 packed = uvec4(0u);
  encodeTexel(packed, 0u, normalized(kTapsZ, pc.src_size.z, s0));
  if (kTexelsPerVec > 1u) encodeTexel(packed, 1u, normalized(kTapsZ, pc.src_size.z, s1));
  if (kTexelsPerVec > 2u) {
    encodeTexel(packed, 2u, normalized(kTapsZ, pc.src_size.z, s2));
    encodeTexel(packed, 3u, normalized(kTapsZ, pc.src_size.z, s3));
  }
  dst[dstIndex(z, y, chunk)] = packed;
}
