#version 460
// Evaluates a list of boxes on a summed-area table through sat_lookup.glsl, exactly as a filter
// would read it: for the tests and `texfilter sat-accuracy`. Per box it writes the box sum in
// stored units and the box mean in value units, both fp64.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "sat_lookup.glsl"

layout(local_size_x = SAT_QUERY_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;

layout(push_constant) uniform Push { SatQueryPush pc; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Boxes { uvec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 32) writeonly buffer Results { dvec4 v[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.result.z) return;
  SatTableRef table = SatTableRef(pc.table.xy);
  uvec4 box = Boxes(pc.table.zw).v[i];
  Results results = Results(pc.result.xy);
  results.v[2u * i] = satBoxSumStored(table, satHeader(table), box.xy, box.zw);
  results.v[2u * i + 1u] = satBoxMeanPrecise(table, box.xy, box.zw);
}
