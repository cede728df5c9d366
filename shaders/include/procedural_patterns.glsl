// Procedural texture patterns evaluated at a texel centre p in [0,1]^dim, in linear colour.
// The CPU twin is src/texture/procedural_reference.cpp (same formulas, used by the tests).
#ifndef TEXFILTER_PROCEDURAL_PATTERNS_GLSL
#define TEXFILTER_PROCEDURAL_PATTERNS_GLSL

#include "integer_hash.h"

float latticeValue(uvec3 i, uint seed) {
  uint h = lowbias32(i.x + lowbias32(i.y + lowbias32(i.z + lowbias32(seed))));
  return float(h >> 8) * (1.0 / 16777216.0);
}

// Tileable fractal value noise: lattice indices wrap with the period of each octave.
float valueNoise(vec3 p, uint dim, uint cells, uint octaves, uint seed) {
  float sum = 0.0;
  float amplitude = 1.0;
  float total = 0.0;
  for (uint o = 0u; o < octaves; ++o) {
    uint period = cells << o;
    vec3 q = p * float(period);
    if (dim < 2u) q.y = 0.0;
    if (dim < 3u) q.z = 0.0;
    vec3 cell = floor(q);
    vec3 f = q - cell;
    f = f * f * (3.0 - 2.0 * f);
    uvec3 i0 = uvec3(cell) % uvec3(period);
    uvec3 i1 = (i0 + uvec3(1u)) % uvec3(period);
    uint s = seed * 31u + o;
    float c000 = latticeValue(uvec3(i0.x, i0.y, i0.z), s);
    float c100 = latticeValue(uvec3(i1.x, i0.y, i0.z), s);
    float c010 = latticeValue(uvec3(i0.x, i1.y, i0.z), s);
    float c110 = latticeValue(uvec3(i1.x, i1.y, i0.z), s);
    float c001 = latticeValue(uvec3(i0.x, i0.y, i1.z), s);
    float c101 = latticeValue(uvec3(i1.x, i0.y, i1.z), s);
    float c011 = latticeValue(uvec3(i0.x, i1.y, i1.z), s);
    float c111 = latticeValue(uvec3(i1.x, i1.y, i1.z), s);
    float x00 = mix(c000, c100, f.x);
    float x10 = mix(c010, c110, f.x);
    float x01 = mix(c001, c101, f.x);
    float x11 = mix(c011, c111, f.x);
    float v = mix(mix(x00, x10, f.y), mix(x01, x11, f.y), f.z);
    sum += amplitude * v;
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}

#endif
