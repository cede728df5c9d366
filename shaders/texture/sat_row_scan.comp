#version 460
// Summed-area table build, pass 2 of 4: per row, an exclusive scan of the strip sums in place
// (each becomes the sum of the row left of its strip) and the row's total, for the mean. One
// invocation walks one row: the rows are independent and a serial walk is work-efficient.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "sat_build.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

void main() {
  uint y = gl_GlobalInvocationID.x;
  if (y >= satHeight()) return;
  SatScratch sums = satStripSums();
  uint first = y * satStrips();
  dvec4 left = dvec4(0.0);
  for (uint strip = 0u; strip < satStrips(); ++strip) {
    dvec4 s = sums.v[first + strip];
    sums.v[first + strip] = left;
    left = satAdd(left, s);
  }
  satRowTotals().v[y] = left;
}
