#version 460
// Builds one mip level of a 1D texture from the level above it (one dispatch per level; the
// weights and the sRGB/float handling are in include/mip_downsample.glsl). Level l is read and
// level l+1 written through UINT views of a MUTABLE_FORMAT image.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
#include "mip_types.h"

layout(local_size_x = MIP_GROUP_SIZE_1D) in;

layout(set = 0, binding = MIP_BINDING_SRC) uniform utexture1D src;
layout(set = 0, binding = MIP_BINDING_DST) writeonly uniform uimage1D dst;

uvec4 fetchSource(ivec3 p) { return texelFetch(src, p.x, 0); }

#include "mip_downsample.glsl"

void main() {
  uvec3 d = gl_GlobalInvocationID;
  if (d.x >= pc.dst_size.x) return;
  imageStore(dst, int(d.x), encodeStored(downsample(d)));
}
