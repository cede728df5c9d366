#version 460
// Custom `trilinear`: the lecture's level selection D = max(|(du/dx, dv/dx)|, |(du/dy, dv/dy)|)
// in texels, d = log2 D; bilinear in the two levels adjacent to d, then linear interpolation
// between them by the fraction of d. CPU twin: src/filters/basic_filters.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

void main() {
  Footprint f = pixelFootprint();
  out_color = shade(mipLinear(f.coord, clampLod(lodFromLongerEdge(f))));
}
