#version 460
// Builds one mip level of a 3D texture from the level above it (one dispatch per level; the
// weights and the sRGB/float handling are in include/mip_downsample.glsl). Level l is read and
// level l+1 written through UINT views of a MUTABLE_FORMAT image.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
#include "mip_types.h"

layout(local_size_x = MIP_GROUP_SIZE_2D, local_size_y = MIP_GROUP_SIZE_2D) in;

layout(set = 0, binding = MIP_BINDING_SRC) uniform utexture3D src;
layout(set = 0, binding = MIP_BINDING_DST) writeonly uniform uimage3D dst;

uvec4 fetchSource(ivec3 p) { return texelFetch(src, p, 0); }

#include "mip_downsample.glsl"

void main() {
  uvec3 d = gl_GlobalInvocationID;
  if (any(greaterThanEqual(d, pc.dst_size.xyz))) return;
  imageStore(dst, ivec3(d), encodeStored(downsample(d)));
}
