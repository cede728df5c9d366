#version 460
// Custom `bicubic`: the uniform cubic B-spline reconstruction of level 0, the 4x4 texels around
// the coordinate weighted by the B-spline's basis functions (smoother than bilinear, C2, never
// rings, blurs slightly: it approximates rather than interpolates). No mip chain, so it aliases
// under minification like bilinear. CPU twin: src/filters/bicubic_filter.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

// The weights of the texels at offsets -1, 0, 1, 2 from floor(p), t = fract(p).
vec4 bsplineWeights(float t) {
  float s = 1.0 - t;
  return vec4(s * s * s, 4.0 - 6.0 * t * t + 3.0 * t * t * t, 4.0 - 6.0 * s * s + 3.0 * s * s * s, t * t * t) / 6.0;
}

void main() {
  Footprint f = pixelFootprint();
  vec2 p = f.coord.xy * vec2(levelSize(0).xy) - 0.5;  // texel centres at integers
  vec2 i = floor(p);
  vec4 wx = bsplineWeights(p.x - i.x), wy = bsplineWeights(p.y - i.y);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 4; ++y) {
    vec4 row = vec4(0.0);
    for (int x = 0; x < 4; ++x) row += wx[x] * fetchTexel(ivec3(int(i.x) + x - 1, int(i.y) + y - 1, 0), 0);
    sum += wy[y] * row;
  }
  out_color = shade(sum);
}
