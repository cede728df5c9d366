#version 460
// Custom `linear-mip-nearest`: one mip level chosen by rounding d = log2 D, bilinear in it.
// CPU twin: src/filters/basic_filters.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

void main() {
  Footprint f = pixelFootprint();
  int level = nearestLevel(clampLod(lodFromLongerEdge(f)));
  out_color = shade(linearTexel(f.coord, level));
}
