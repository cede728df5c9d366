#version 460
// Custom `aniso-N`: anisotropic filtering. The footprint's ellipse (SVD of the Jacobian) gives
// the major and minor axes in texels; the level comes from the minor axis, widened so that
// major/minor <= N; n = min(ceil(major/minor), N) trilinear probes are spread evenly over the
// major axis (offsets ((k + 0.5)/n - 0.5) * major), each with weight 1/n: a box along the major
// axis, the shape of a pixel's pre-image. CPU twin: src/filters/aniso_filter.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

layout(constant_id = SPEC_MAX_ANISO) const int MAX_ANISO = 16;

void main() {
  Footprint f = pixelFootprint();
  Ellipse e = footprintEllipse(f);
  float minor = max(e.minor, e.major / float(MAX_ANISO));
  float lambda = clampLod(safeLog2(minor));
  int n = int(clamp(ceil(e.major / safeDivisor(minor)), 1.0, float(MAX_ANISO)));
  vec2 axis = e.major_dir * e.major / vec2(levelSize(0).xy);  // normalized units
  out_color = shade(probesAlongAxis(f.coord, axis, n, lambda));
}
