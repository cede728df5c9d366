// Texel reads for the custom filter modes: wrap modes applied to integer texel coordinates,
// texelFetch from one mip level (no hardware filtering), and the bilinear/linear building block.
// The CPU twin is src/filters/cpu_texture.cpp.
#ifndef TEXFILTER_TEXEL_ACCESS_GLSL
#define TEXFILTER_TEXEL_ACCESS_GLSL

#include "fragment_common.glsl"

// i mod period in [0, period) without integer division, which CPU drivers such as lavapipe run
// lane by lane: a float quotient, then one correction step. Exact while |i| / period < 2^22 (the
// quotient is then off by at most one); beyond that the clamp keeps the index inside the level.
int floorMod(int i, int period) {
  int r = i - int(floor(float(i) / float(period))) * period;
  r += r < 0 ? period : (r >= period ? -period : 0);
  return clamp(r, 0, period - 1);
}

// The wrapped indices of texels i and i + 1 along an axis (one remainder for both); in0/in1
// false where a texel is the border.
void wrapPair(int i, int size, uint mode, out int i0, out int i1, out bool in0, out bool in1) {
  in0 = true;
  in1 = true;
  if (mode == WRAP_REPEAT) {
    i0 = floorMod(i, size);
    i1 = i0 + 1 == size ? 0 : i0 + 1;
  } else if (mode == WRAP_MIRRORED_REPEAT) {
    int r0 = floorMod(i, 2 * size);
    int r1 = r0 + 1 == 2 * size ? 0 : r0 + 1;
    i0 = r0 >= size ? 2 * size - 1 - r0 : r0;
    i1 = r1 >= size ? 2 * size - 1 - r1 : r1;
  } else if (mode == WRAP_CLAMP_TO_EDGE) {
    i0 = clamp(i, 0, size - 1);
    i1 = clamp(i + 1, 0, size - 1);
  } else {
    i0 = i;
    i1 = i + 1;
    in0 = i0 >= 0 && i0 < size;
    in1 = i1 >= 0 && i1 < size;
  }
}

// Applies the wrap mode to texel index i of an axis of `size` texels; false means the border.
bool wrapTexel(inout int i, int size, uint mode) {
  int i0, i1;
  bool in0, in1;
  wrapPair(i, size, mode, i0, i1, in0, in1);  // i1 is unused and folds away
  i = i0;
  return in0;
}

int levelCount() {
  if (TEXTURE_DIM == 1) return textureQueryLevels(texture_1d);
  if (TEXTURE_DIM == 3) return textureQueryLevels(texture_3d);
  return textureQueryLevels(texture_2d);
}

ivec3 baseSize() {
  if (TEXTURE_DIM == 1) return ivec3(textureSize(texture_1d, 0), 1, 1);
  if (TEXTURE_DIM == 3) return textureSize(texture_3d, 0);
  return ivec3(textureSize(texture_2d, 0), 1);
}

// Computed from level 0 (Vulkan: max(1, size >> level)) rather than textureSize(t, level):
// lavapipe takes textureSize's level from one lane for all eight lanes it runs together.
ivec3 levelSize(int level) { return max(baseSize() >> level, ivec3(1)); }

// The texel at already wrapped index t (inside: false for the border colour).
vec4 fetchWrapped(ivec3 t, bool inside, int level) {
  if (!inside) return scene.border_color;
  if (TEXTURE_DIM == 1) return texelFetch(texture_1d, t.x, level);
  if (TEXTURE_DIM == 3) return texelFetch(texture_3d, t, level);
  return texelFetch(texture_2d, t.xy, level);
}

vec4 fetchTexel(ivec3 t, int level) {
  ivec3 size = levelSize(level);
  bool inside = wrapTexel(t.x, size.x, WRAP_X);
  if (TEXTURE_DIM >= 2) inside = wrapTexel(t.y, size.y, WRAP_Y) && inside;
  if (TEXTURE_DIM == 3) inside = wrapTexel(t.z, size.z, WRAP_Z) && inside;
  return fetchWrapped(t, inside, level);
}

// The texel containing normalized coordinate `coord` at `level`.
vec4 nearestTexel(vec3 coord, int level) {
  vec3 size = vec3(levelSize(level));
  return fetchTexel(ivec3(floor(coord * size)), level);
}

// Bilinear (1D: linear, 3D: trilinear-in-space) reconstruction at `level`. Each axis's two
// neighbouring indices are wrapped once and shared by the texels that use them.
vec4 linearTexel(vec3 coord, int level) {
  ivec3 size = levelSize(level);
  vec3 x = coord * vec3(size) - 0.5;
  vec3 base = floor(x);
  vec3 f = x - base;
  ivec3 i = ivec3(base), i0, i1;
  bvec3 in0 = bvec3(true), in1 = bvec3(true);
  wrapPair(i.x, size.x, WRAP_X, i0.x, i1.x, in0.x, in1.x);
  if (TEXTURE_DIM == 1)
    return mix(fetchWrapped(ivec3(i0.x, 0, 0), in0.x, level), fetchWrapped(ivec3(i1.x, 0, 0), in1.x, level), f.x);
  wrapPair(i.y, size.y, WRAP_Y, i0.y, i1.y, in0.y, in1.y);
  int z0 = 0, z1 = 0;
  if (TEXTURE_DIM == 3) wrapPair(i.z, size.z, WRAP_Z, z0, z1, in0.z, in1.z);
  vec4 c00 = mix(fetchWrapped(ivec3(i0.x, i0.y, z0), in0.x && in0.y && in0.z, level),
                 fetchWrapped(ivec3(i1.x, i0.y, z0), in1.x && in0.y && in0.z, level), f.x);
  vec4 c10 = mix(fetchWrapped(ivec3(i0.x, i1.y, z0), in0.x && in1.y && in0.z, level),
                 fetchWrapped(ivec3(i1.x, i1.y, z0), in1.x && in1.y && in0.z, level), f.x);
  vec4 c0 = mix(c00, c10, f.y);
  if (TEXTURE_DIM == 2) return c0;
  vec4 c01 = mix(fetchWrapped(ivec3(i0.x, i0.y, z1), in0.x && in0.y && in1.z, level),
                 fetchWrapped(ivec3(i1.x, i0.y, z1), in1.x && in0.y && in1.z, level), f.x);
  vec4 c11 = mix(fetchWrapped(ivec3(i0.x, i1.y, z1), in0.x && in1.y && in1.z, level),
                 fetchWrapped(ivec3(i1.x, i1.y, z1), in1.x && in1.y && in1.z, level), f.x);
  return mix(c0, mix(c01, c11, f.y), f.z);
}

#endif
