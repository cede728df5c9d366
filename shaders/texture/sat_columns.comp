#version 460
// Summed-area table build, pass 3 of 3: writes every entry. One invocation owns one strip of
// SAT_STRIP_WIDTH columns and walks down the whole image, keeping each column's running sum in
// registers; the carry from the left of its strip comes from pass 1, so no invocation ever waits
// for another (lavapipe runs workgroups to completion: no cross-workgroup spin-waits). The
// texture is read once here and once in pass 1; each entry is written once.
//   S(x0 + k + 1, y + 1) = sum_{j <= y} left(j)  +  sum_{k' <= k} column(x0 + k', y)
// where left(j) is the sum of row j left of the strip and column(x, y) = sum_{j <= y} v(x, j).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_samplerless_texture_functions : require
#define SAT_READS_SOURCE
#include "sat_build.glsl"

// Eight invocations (one SIMD row on lavapipe) per workgroup: a 512-texel-wide image still
// spreads over eight workgroups, so every CPU thread gets some.
layout(local_size_x = 8, local_size_y = 1, local_size_z = 1) in;

void main() {
  uint strip = gl_GlobalInvocationID.x;
  if (strip >= satStrips()) return;
  SatTableOut table = satTable();
  uint x0 = strip * SAT_STRIP_WIDTH;
  uint width = satWidth();
  dvec4 offset = dvec4(table.header.offset);
  // Row 0 and column 0 (zero) are pass 2's.

  dvec4 column[SAT_STRIP_WIDTH];
  for (uint k = 0u; k < SAT_STRIP_WIDTH; ++k) column[k] = dvec4(0.0);
  dvec4 above_left = dvec4(0.0);  // sum of left(j) over the rows so far
  SatScratch lefts = satStripSums();
  for (uint y = 0u; y < satHeight(); ++y) {
    dvec4 left = lefts.v[y * satStrips() + strip] - double(x0) * offset;
    above_left = satAdd(above_left, left);
    dvec4 run = above_left;
    for (uint k = 0u; k < SAT_STRIP_WIDTH; ++k) {
      if (x0 + k < width) {
        column[k] = satAdd(column[k], satSourceValue(ivec2(x0 + k, y)) - offset);
        run = satAdd(run, column[k]);
        satStore(table, uvec2(x0 + k + 1u, y + 1u), run);
      }
    }
  }
}
