#version 460
// Custom `nearest`: the texel of level 0 that contains the interpolated coordinate (unfiltered).
// CPU twin: src/filters/basic_filters.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

void main() { out_color = shade(nearestTexel(textureCoord(), 0)); }
