#version 460
// Summed-area table build, pass 1 of 4: the sum of every row segment of SAT_STRIP_WIDTH texels
// (a "strip"), in stored units, into the strip-sums scratch buffer. Pass 2 turns these into the
// carry from the left that pass 4 needs, so pass 4 can read the texture only once more.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_samplerless_texture_functions : require
#define SAT_READS_SOURCE
#include "sat_build.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

void main() {
  uint strip = gl_GlobalInvocationID.x;
  uint y = gl_GlobalInvocationID.y;
  if (strip >= satStrips() || y >= satHeight()) return;
  uint x0 = strip * SAT_STRIP_WIDTH;
  dvec4 sum = dvec4(0.0);
  for (uint k = 0u; k < SAT_STRIP_WIDTH; ++k)
    if (x0 + k < satWidth()) sum = satAdd(sum, satSourceValue(ivec2(x0 + k, y)));
  satStripSums().v[y * satStrips() + strip] = sum;
}
