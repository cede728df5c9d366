#version 460
// The row-prefix table (shaders/include/row_prefix_types.h): one invocation walks one row of
// level 0 and writes its W + 1 prefix entries, accumulated in fp64 from the values texelFetch
// returns (sRGB decoded, like the reference's own fetches). The rows are independent.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_samplerless_texture_functions : require
#include "row_prefix_types.h"

layout(local_size_x = ROW_PREFIX_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;
layout(push_constant) uniform Push { RowPrefixPush pc; };
layout(set = 0, binding = 0) uniform texture2D source_texture;
layout(buffer_reference, std430, buffer_reference_align = 32) writeonly buffer RowPrefixOut { dvec4 g[]; };

void main() {
  uint y = gl_GlobalInvocationID.x;
  uint width = pc.size.x;
  if (y >= pc.size.y) return;
  RowPrefixOut table = RowPrefixOut(pc.size.zw);
  uint height = pc.size.y;
  dvec4 first_texel = dvec4(texelFetch(source_texture, ivec2(0, y), 0));
  dvec4 sum = dvec4(0.0), prev = first_texel;
  table.g[rowPrefixEntry(height, y, 0u)] = sum;
  for (uint x = 0u; x < width; ++x) {
    dvec4 next = x + 1u < width ? dvec4(texelFetch(source_texture, ivec2(x + 1u, y), 0)) : first_texel;
    sum += 0.5 * (prev + next);
    table.g[rowPrefixEntry(height, y, x + 1u)] = sum;
    prev = next;
  }
}
