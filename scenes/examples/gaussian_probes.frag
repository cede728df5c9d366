#version 460
// An example user filter (docs/writing-a-filter.md): an elliptical Gaussian approximated by
// trilinear probes along the footprint ellipse's major axis, each weighted by the Gaussian of
// its distance from the centre. The level comes from the minor axis (widened so the ellipse is
// at most 16:1); the probe count grows with the eccentricity, one probe per minor-axis length,
// odd so that one probe sits on the centre. 2D textures, needs the mip chain.
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"

const float kMaxRatio = 16.0;
const float kSigma = 0.5;  // of the Gaussian, in units of the major semi-axis

vec4 filterTexture(Footprint f) {
  Ellipse e = footprintEllipse(f);
  float major = max(e.major, 1e-8);
  float minor = max(e.minor, major / kMaxRatio);
  float lod = clampLod(safeLog2(2.0 * minor));
  int n = 2 * int(ceil(0.5 * (major / minor))) + 1;  // 1 for a circle, 17 at 16:1
  vec2 axis = e.major_dir * major / vec2(levelSize(0).xy);  // the major semi-axis, normalized units
  vec4 sum = vec4(0.0);
  float weights = 0.0;
  for (int k = 0; k < n; ++k) {
    float s = n == 1 ? 0.0 : 2.0 * float(k) / float(n - 1) - 1.0;  // -1 .. 1 along the semi-axis
    float w = exp(-0.5 * (s * s) / (kSigma * kSigma));
    sum += w * mipLinear(f.coord + vec3(s * axis, 0.0), lod);
    weights += w;
  }
  return sum / weights;
}
