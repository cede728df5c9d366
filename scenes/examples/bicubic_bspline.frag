#version 460
// An example user filter (docs/writing-a-filter.md): uniform cubic B-spline reconstruction, a
// smoother and wider kernel than bilinear (it blurs, but never rings), on the two mip levels
// around the longer edge's LOD, blended like trilinear. 16 texel fetches per level, 2D textures.
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"

// The four B-spline weights of the texels at offsets -1, 0, 1, 2 from floor(p), t = fract(p).
vec4 bsplineWeights(float t) {
  float s = 1.0 - t;
  return vec4(s * s * s, 4.0 - 6.0 * t * t + 3.0 * t * t * t, 4.0 - 6.0 * s * s + 3.0 * s * s * s, t * t * t) / 6.0;
}

vec4 bspline(vec2 coord, int level) {
  vec2 p = coord * vec2(levelSize(level).xy) - 0.5;  // texel centres at integers
  vec2 i = floor(p);
  vec4 wx = bsplineWeights(p.x - i.x), wy = bsplineWeights(p.y - i.y);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 4; ++y) {
    vec4 row = vec4(0.0);
    for (int x = 0; x < 4; ++x) row += wx[x] * fetchTexel(ivec3(int(i.x) + x - 1, int(i.y) + y - 1, 0), level);
    sum += wy[y] * row;
  }
  return sum;
}

vec4 filterTexture(Footprint f) {
  float lod = clampLod(lodFromLongerEdge(f));
  int lo = int(floor(lod));
  int hi = min(lo + 1, levelCount() - 1);
  vec4 a = bspline(f.coord.xy, lo);
  if (hi == lo || lod == float(lo)) return a;
  return mix(a, bspline(f.coord.xy, hi), lod - float(lo));
}
