#version 460
// Custom `hwtap-trilinear`: custom trilinear's level (the lecture's D = max(|d/dx|, |d/dy|) in
// texels, exact log2, the scene's bias and clamps) passed to one hardware trilinear lookup
// (textureLod). CPU twin: cpuTrilinear (src/filters/basic_filters.cpp), up to the sampler's
// fixed-point positions and level weights.
#extension GL_GOOGLE_include_directive : require
#include "hardware_taps.glsl"

void main() {
  Footprint f = pixelFootprint();
  out_color = shade(hardwareTap(f.coord, clampLod(lodFromLongerEdge(f))));
}
