#version 460
// Custom `line`: the lecture's "even more accurate filtering". The level comes from the SHORTER
// edge of the pre-image, D = min(|(du/dx, dv/dx)|, |(du/dy, dv/dy)|); the pre-image is rasterised
// as a line segment along its longer edge: trilinear probes spaced at most one texel of that
// level apart, equal weights. Cap: LINE_MAX_PROBES (32) probes; a longer edge raises the level
// until the spacing fits again. CPU twin: src/filters/line_filter.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

void main() {
  Footprint f = pixelFootprint();
  float lx = length(f.dx.xy), ly = length(f.dy.xy);
  vec2 major = lx >= ly ? f.dx.xy : f.dy.xy;  // texels of level 0
  float major_len = max(lx, ly);
  float lambda = clampLod(safeLog2(min(lx, ly)));
  // Probes one texel of level lambda apart, at most LINE_MAX_PROBES of them.
  float spacing = exp2(lambda);
  float needed = ceil(major_len / spacing);
  if (needed > float(LINE_MAX_PROBES)) {
    lambda = clampLod(safeLog2(major_len / float(LINE_MAX_PROBES)) - scene.lod.x);
    needed = ceil(major_len / exp2(lambda));
  }
  int n = int(clamp(needed, 1.0, float(LINE_MAX_PROBES)));
  vec2 axis = major / vec2(levelSize(0).xy);
  out_color = shade(probesAlongAxis(f.coord, axis, n, lambda));
}
