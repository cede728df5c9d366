#version 460
// Summed-area table build, pass 2 of 3: one workgroup writes the table header with, for the
// *_OFFSET encodings, the per-channel offset: the image mean, reduced in fp64 from the row
// totals of pass 1 (pass 3 subtracts it from every texel before summing), and the table's zero
// row 0 and column 0.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "sat_build.glsl"

#define MEAN_GROUP_SIZE 64
layout(local_size_x = MEAN_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;

shared dvec4 partial[MEAN_GROUP_SIZE];

vec4 valueRange() {
  if (SOURCE == SAT_SOURCE_UNORM8) return vec4(255.0);
  if (SOURCE == SAT_SOURCE_FLOAT) return vec4(1.0);
  return vec4(65535.0);
}

void main() {
  uint i = gl_LocalInvocationID.x;
  dvec4 sum = dvec4(0.0);
  if (OFFSET)
    for (uint y = i; y < satHeight(); y += MEAN_GROUP_SIZE) sum += satRowTotals().v[y];
  partial[i] = sum;
  SatTableOut table = satTable();
  for (uint x = i; x <= satWidth(); x += MEAN_GROUP_SIZE) satStore(table, uvec2(x, 0u), dvec4(0.0));
  for (uint y = i + 1u; y <= satHeight(); y += MEAN_GROUP_SIZE) satStore(table, uvec2(0u, y), dvec4(0.0));
  barrier();
  for (uint n = MEAN_GROUP_SIZE / 2; n > 0u; n /= 2u) {
    if (i < n) partial[i] += partial[i + n];
    barrier();
  }
  if (i != 0u) return;
  SatHeader h;
  h.size = uvec4(satWidth(), satHeight(), ENCODING, SOURCE);
  h.offset = OFFSET ? vec4(partial[0] / (double(satWidth()) * double(satHeight()))) : vec4(0.0);
  h.range = valueRange();
  h.pitch = uvec4(satWidth() + 1u, satEntryWords(ENCODING), 0u, 0u);
  table.header = h;
}
