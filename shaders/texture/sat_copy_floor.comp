#version 460
// The copy floor of a summed-area table build: reads every texel once and writes its entry in
// the table's encoding, the least any builder must move. The build is measured against it
// (target: no more than 3x). Not a table: no prefix sums, no header.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_samplerless_texture_functions : require
#define SAT_READS_SOURCE
#include "sat_build.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= satWidth() || p.y >= satHeight()) return;
  satStore(satTable(), p + 1u, satSourceValue(ivec2(p)));
}
