#version 460
// The row-prefix table's column sums (shaders/include/row_prefix_types.h): one invocation walks
// one column n of the row-prefix table (entries side by side there) and writes its H + 1 running
// sums S_k[n], accumulated in fp64. The columns are independent.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "row_prefix_types.h"

layout(local_size_x = ROW_PREFIX_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;
layout(push_constant) uniform Push { RowPrefixPush pc; };
layout(buffer_reference, std430, buffer_reference_align = 32) readonly buffer RowPrefixIn { dvec4 g[]; };
layout(buffer_reference, std430, buffer_reference_align = 32) writeonly buffer ColumnPrefixOut { dvec4 s[]; };

void main() {
  uint n = gl_GlobalInvocationID.x;
  uint width = pc.size.x, height = pc.size.y;
  if (n > width) return;
  RowPrefixIn rows = RowPrefixIn(pc.size.zw);
  ColumnPrefixOut columns = ColumnPrefixOut(pc.columns.xy);
  dvec4 sum = dvec4(0.0);
  columns.s[columnPrefixEntry(height, 0u, n)] = sum;
  for (uint k = 0u; k < height; ++k) {
    sum += rows.g[rowPrefixEntry(height, k, n)];
    columns.s[columnPrefixEntry(height, k + 1u, n)] = sum;
  }
}
