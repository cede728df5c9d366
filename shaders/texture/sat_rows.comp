#version 460
// Summed-area table build, pass 1 of 3: one invocation walks one row and writes, at the start
// of every strip of SAT_STRIP_WIDTH texels, the sum of the row left of it (the carry from the
// left that pass 3 needs), then the row's total (for the mean of pass 2). Sums are in stored
// units and raw (no offset: pass 3 subtracts x0 * offset). The rows are independent, so the
// serial walk is work-efficient and no invocation waits for another.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_samplerless_texture_functions : require
#define SAT_READS_SOURCE
#include "sat_build.glsl"

// Eight rows (one SIMD row on lavapipe) per workgroup: a short image still spreads over threads.
layout(local_size_x = 8, local_size_y = 1, local_size_z = 1) in;

void main() {
  uint y = gl_GlobalInvocationID.x;
  if (y >= satHeight()) return;
  SatScratch lefts = satStripSums();
  uint first = y * satStrips();
  dvec4 left = dvec4(0.0);
  for (uint x = 0u; x < satWidth(); ++x) {
    if (x % SAT_STRIP_WIDTH == 0u) lefts.v[first + x / SAT_STRIP_WIDTH] = left;
    left = satAdd(left, satSourceValue(ivec2(x, y)));
  }
  satRowTotals().v[y] = left;
}
