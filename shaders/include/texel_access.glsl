// Texel reads for the custom filter modes: wrap modes applied to integer texel coordinates,
// texelFetch from one mip level (no hardware filtering), and the bilinear/linear building block.
// The CPU twin is src/filters/cpu_texture.cpp.
#ifndef TEXFILTER_TEXEL_ACCESS_GLSL
#define TEXFILTER_TEXEL_ACCESS_GLSL

#include "fragment_common.glsl"

// Applies the wrap mode to texel index i of an axis of `size` texels; false means the border.
bool wrapTexel(inout int i, int size, uint mode) {
  if (mode == WRAP_CLAMP_TO_EDGE) {
    i = clamp(i, 0, size - 1);
    return true;
  }
  if (mode == WRAP_CLAMP_TO_BORDER) return i >= 0 && i < size;
  int period = mode == WRAP_MIRRORED_REPEAT ? 2 * size : size;
  int r = i - (i / period) * period;  // truncating division: r in (-period, period)
  if (r < 0) r += period;
  if (r >= size) r = period - 1 - r;  // mirrored half
  i = r;
  return true;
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

vec4 fetchTexel(ivec3 t, int level) {
  ivec3 size = levelSize(level);
  bool inside = wrapTexel(t.x, size.x, scene.wrap.x);
  if (TEXTURE_DIM >= 2) inside = wrapTexel(t.y, size.y, scene.wrap.y) && inside;
  if (TEXTURE_DIM == 3) inside = wrapTexel(t.z, size.z, scene.wrap.z) && inside;
  if (!inside) return scene.border_color;
  if (TEXTURE_DIM == 1) return texelFetch(texture_1d, t.x, level);
  if (TEXTURE_DIM == 3) return texelFetch(texture_3d, t, level);
  return texelFetch(texture_2d, t.xy, level);
}

// The texel containing normalized coordinate `coord` at `level`.
vec4 nearestTexel(vec3 coord, int level) {
  vec3 size = vec3(levelSize(level));
  return fetchTexel(ivec3(floor(coord * size)), level);
}

// Bilinear (1D: linear, 3D: trilinear-in-space) reconstruction at `level`.
vec4 linearTexel(vec3 coord, int level) {
  vec3 x = coord * vec3(levelSize(level)) - 0.5;
  vec3 base = floor(x);
  vec3 f = x - base;
  ivec3 i = ivec3(base);
  if (TEXTURE_DIM == 1) return mix(fetchTexel(i, level), fetchTexel(i + ivec3(1, 0, 0), level), f.x);
  vec4 c00 = mix(fetchTexel(i, level), fetchTexel(i + ivec3(1, 0, 0), level), f.x);
  vec4 c10 = mix(fetchTexel(i + ivec3(0, 1, 0), level), fetchTexel(i + ivec3(1, 1, 0), level), f.x);
  vec4 c0 = mix(c00, c10, f.y);
  if (TEXTURE_DIM == 2) return c0;
  vec4 c01 = mix(fetchTexel(i + ivec3(0, 0, 1), level), fetchTexel(i + ivec3(1, 0, 1), level), f.x);
  vec4 c11 = mix(fetchTexel(i + ivec3(0, 1, 1), level), fetchTexel(i + ivec3(1, 1, 1), level), f.x);
  return mix(c0, mix(c01, c11, f.y), f.z);
}

#endif
