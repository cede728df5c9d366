#version 460
// Ground truth for the benchmark: the box-filtered integral of the texture over the pixel's
// pre-image, by stratified jittered supersampling. Every sample gets its exact texture
// coordinate: with perspective interpolation q = coord * w' and r = w' (w' = gl_FragCoord.w =
// 1/w) are linear in screen space on a planar triangle, so coord(x + dx, y + dy) =
// (q + dq) / (r + dr) exactly from their screen derivatives; affine coordinates are linear
// themselves. Each sample is level 0 with bilinear reconstruction (level 0 only: lavapipe takes
// texelFetch's level once per 2x2 quad). Samples beyond the horizon (r + dr <= 0) are no part of
// the plane and are left out.
//
// The pixel is split into nx x ny strata, nx following the length of the pre-image's x edge in
// texels times the density (ny likewise), within [min, max] per axis; each stratum into 2x2
// sub-strata, of which pass p takes one (a per-stratum random rotation), jittered. A draw does the
// stratum rows j = band (mod bands). Output: rgb = the mean of the draw's samples (shaded), a =
// their count; src/eval/reference.cpp sums the draws. Parameters: ReferencePush
// (shaders/include/reference_types.h).
#extension GL_GOOGLE_include_directive : require
#include "reference_types.h"
#define SCENE_PUSH_TYPE ReferencePush
#include "texel_access.glsl"
#include "integer_hash.h"

float unitFloat(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// Whole wrap periods off (repeat: 1, mirrored repeat: 2), clamps to a texel-safe range: the same
// texels, and a fraction that keeps its bits far from the origin (near the horizon).
float nearOrigin(float c, uint mode) {
  if (mode == WRAP_REPEAT) return c - floor(c);
  if (mode == WRAP_MIRRORED_REPEAT) return c - 2.0 * floor(0.5 * c);
  return clamp(c, -1.0, 2.0);
}

vec3 nearOrigin(vec3 c) {
  return vec3(nearOrigin(c.x, WRAP_X), nearOrigin(c.y, WRAP_Y), nearOrigin(c.z, WRAP_Z));
}

void main() {
  uint pass_index = draw.pass_index;
  int band = int(draw.band);
  int bands = max(int(draw.bands), 1);
  int lo = int(draw.min_axis);
  int hi = int(draw.max_axis);
  float density = draw.density;

  // Screen-linear numerator and denominator, and their (exact) screen derivatives.
  vec3 q;
  float r;
  if (AFFINE) {
    q = textureCoord();
    r = 1.0;
  } else {
    r = gl_FragCoord.w;
    q = v_coord * r;
  }
  vec3 dqx = dFdxFine(q), dqy = dFdyFine(q);
  float drx = AFFINE ? 0.0 : dFdxFine(r), dry = AFFINE ? 0.0 : dFdyFine(r);
  if (TEXTURE_DIM < 3) { q.z = 0.0; dqx.z = 0.0; dqy.z = 0.0; }
  if (TEXTURE_DIM < 2) { q.y = 0.0; dqx.y = 0.0; dqy.y = 0.0; }

  // The pre-image's edges at the pixel centre, in texels of level 0.
  vec3 size = vec3(levelSize(0));
  vec3 jx = (dqx * r - q * drx) / (r * r) * size;
  vec3 jy = (dqy * r - q * dry) / (r * r) * size;
  int nx = strataAlong(length(jx), lo, hi, density);
  int ny = strataAlong(length(jy), lo, hi, density);

  uvec2 pixel = uvec2(gl_FragCoord.xy);
  uint pixel_seed = lowbias32(pixel.x ^ lowbias32(pixel.y ^ 0x9e3779b9u));
  vec4 sum = vec4(0.0);
  float count = 0.0;
  for (int j = band; j < ny; j += bands) {
    vec4 row = vec4(0.0);  // two-level sums keep fp32 rounding small for large counts
    float row_count = 0.0;
    for (int i = 0; i < nx; ++i) {
      uint stratum = lowbias32(pixel_seed ^ uint(j * 4096 + i));
      uint sub = (pass_index + stratum) & 3u;
      uint jitter = lowbias32(stratum ^ lowbias32(pass_index + 1u));
      vec2 offset = vec2((float(i) + 0.5 * (float(sub & 1u) + unitFloat(jitter))) / float(nx),
                         (float(j) + 0.5 * (float(sub >> 1) + unitFloat(lowbias32(jitter)))) / float(ny)) - 0.5;
      float rs = r + drx * offset.x + dry * offset.y;
      if (!(rs > 0.0)) continue;
      vec3 c = (q + dqx * offset.x + dqy * offset.y) / rs;
      if (any(isnan(c)) || any(isinf(c))) continue;
      row += linearTexel(nearOrigin(c), 0);
      row_count += 1.0;
    }
    sum += row;
    count += row_count;
  }
  vec4 mean = count > 0.0 ? sum / count : vec4(0.0);
  out_color = vec4(shade(mean).rgb, count);
}
