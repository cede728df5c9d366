#version 460
// Custom `hwtap-line`: the shorter-edge line filter of line.frag (same level, same probe count
// and placement, equal weights) with each probe one hardware trilinear lookup. CPU twin: cpuLine
// (src/filters/line_filter.cpp), up to the sampler's fixed-point positions and level weights.
#extension GL_GOOGLE_include_directive : require
#include "hardware_taps.glsl"

void main() {
  Footprint f = pixelFootprint();
  float lx = length(f.dx.xy), ly = length(f.dy.xy);
  vec2 major = lx >= ly ? f.dx.xy : f.dy.xy;  // texels of level 0
  float major_len = max(lx, ly);
  float lambda = clampLod(safeLog2(min(lx, ly)));
  float needed = ceil(major_len / exp2(lambda));
  if (needed > float(LINE_MAX_PROBES)) {
    lambda = clampLod(safeLog2(major_len / float(LINE_MAX_PROBES)) - scene.lod.x);
    needed = ceil(major_len / exp2(lambda));
  }
  int n = int(clamp(needed, 1.0, float(LINE_MAX_PROBES)));
  vec2 axis = major / vec2(levelSize(0).xy);
  out_color = shade(hardwareTapsAlongAxis(f.coord, axis, n, lambda));
}
