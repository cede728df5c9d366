#version 460
// Custom `ewa`: Heckbert's elliptical weighted average with a Gaussian weight (the
// formulation of pbrt's MIPMap::EWA). The ellipse comes from the derivatives (semi-axes = the
// derivative vectors) plus a one-texel reconstruction term; eccentricity is clamped to
// MAX_ANISO (16) by widening the minor axis; the level comes from the minor axis and the result
// blends the two adjacent levels. Weight exp(-2 r^2) - exp(-2) inside the ellipse. Texel cap:
// EWA_MAX_TEXELS (1024) per level; a larger bounding box moves to a coarser level.
// CPU twin: src/filters/ewa_filter.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

layout(constant_id = SPEC_MAX_ANISO) const int MAX_ECCENTRICITY = EWA_MAX_ECCENTRICITY;

struct EwaSetup {
  float A, B, C;
  ivec2 lo, hi;  // texel bounding box
  vec2 st;       // centre in texel coordinates of the level
};

EwaSetup ewaSetup(vec2 coord, vec2 d0, vec2 d1, int level) {
  vec2 size = vec2(levelSize(level).xy);
  EwaSetup s;
  s.st = coord * size - 0.5;
  d0 *= size;
  d1 *= size;
  float A = d0.y * d0.y + d1.y * d1.y + 1.0;
  float B = -2.0 * (d0.x * d0.y + d1.x * d1.y);
  float C = d0.x * d0.x + d1.x * d1.x + 1.0;
  float inv_f = 1.0 / (A * C - B * B * 0.25);
  s.A = A * inv_f;
  s.B = B * inv_f;
  s.C = C * inv_f;
  float det = -s.B * s.B + 4.0 * s.A * s.C;
  float inv_det = 1.0 / det;
  vec2 extent = 2.0 * inv_det * sqrt(vec2(det * s.C, s.A * det));
  s.lo = ivec2(ceil(s.st - extent));
  s.hi = ivec2(floor(s.st + extent));
  return s;
}

int boxTexels(EwaSetup s) { return (s.hi.x - s.lo.x + 1) * (s.hi.y - s.lo.y + 1); }

vec4 ewaLevel(EwaSetup s, int level) {
  vec4 sum = vec4(0.0);
  float weights = 0.0;
  for (int t = s.lo.y; t <= s.hi.y; ++t) {
    float tt = float(t) - s.st.y;
    for (int u = s.lo.x; u <= s.hi.x; ++u) {
      float ss = float(u) - s.st.x;
      float r2 = s.A * ss * ss + s.B * ss * tt + s.C * tt * tt;
      if (r2 < 1.0) {
        float w = exp(-2.0 * r2) - exp(-2.0);
        sum += w * fetchTexel(ivec3(u, t, 0), level);
        weights += w;
      }
    }
  }
  return weights > 0.0 ? sum / weights : fetchTexel(ivec3(round(s.st), 0), level);
}

void main() {
  Footprint f = pixelFootprint();
  vec2 size0 = vec2(levelSize(0).xy);
  vec2 d0 = f.dx.xy / size0, d1 = f.dy.xy / size0;  // normalized units
  if (dot(d0, d0) < dot(d1, d1)) { vec2 t = d0; d0 = d1; d1 = t; }
  float major = length(d0 * size0), minor = length(d1 * size0);
  if (minor * float(MAX_ECCENTRICITY) < major && minor > 0.0) {
    float scale = major / (minor * float(MAX_ECCENTRICITY));
    d1 *= scale;
    minor *= scale;
  }
  if (minor == 0.0) {
    // A degenerate footprint: a widened circle of the major radius, or bilinear if both vanish.
    if (major == 0.0) { out_color = shade(linearTexel(f.coord, 0)); return; }
    d1 = vec2(-d0.y, d0.x) / float(MAX_ECCENTRICITY);
    minor = major / float(MAX_ECCENTRICITY);
  }
  float lambda = clampLod(safeLog2(minor));
  int last = levelCount() - 1;
  int lo = int(floor(lambda));
  EwaSetup s0 = ewaSetup(f.coord.xy, d0, d1, lo);
  while (boxTexels(s0) > EWA_MAX_TEXELS && lo < last) {
    lo += 1;
    lambda = float(lo);
    s0 = ewaSetup(f.coord.xy, d0, d1, lo);
  }
  if (boxTexels(s0) > EWA_MAX_TEXELS) {
    // Even the last level is over the cap: the footprint covers the whole texture many times.
    out_color = shade(fetchTexel(ivec3(0), last));
    return;
  }
  int hi = min(lo + 1, last);
  float t = lambda - float(lo);
  vec4 c = ewaLevel(s0, lo);
  if (t > 0.0 && hi != lo) {
    EwaSetup s1 = ewaSetup(f.coord.xy, d0, d1, hi);
    if (boxTexels(s1) <= EWA_MAX_TEXELS) c = mix(c, ewaLevel(s1, hi), t);
  }
  out_color = shade(c);
}
