#version 460
// Custom `bilinear`: the four texels of level 0 around the coordinate, weighted by distance
// (linear for 1D textures, eight texels for 3D). CPU twin: src/filters/basic_filters.cpp.
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

void main() { out_color = shade(linearTexel(textureCoord(), 0)); }
