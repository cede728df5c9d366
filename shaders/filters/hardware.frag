#version 460
// The hardware sampler modes (hw-nearest, hw-bilinear, hw-*-mip-*, hw-trilinear, hw-aniso-N):
// the filtering itself is the sampler object's, set up by src/render/sampler_factory.cpp.
#extension GL_GOOGLE_include_directive : require
#include "fragment_common.glsl"

vec4 filterTexture(vec3 coord) {
  if (TEXTURE_DIM == 1) return texture(texture_1d, coord.x);
  if (TEXTURE_DIM == 3) return texture(texture_3d, coord);
  return texture(texture_2d, coord.xy);
}

void main() { out_color = shade(filterTexture(textureCoord())); }
