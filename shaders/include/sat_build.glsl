// Shared by the summed-area table build passes (shaders/texture/sat_*.comp): their push
// constants, the buffers they reach by device address, the decode of a source texel into the
// table's stored units, and the store of one entry in the table's encoding (layout and encodings:
// sat_lookup.glsl). Every pass accumulates in fp64: integer sums are exact there (the largest,
// 65535 * 16384 * 16384, is below 2^53), the offset strategies need it, and the naive fp32
// baseline rounds each fp64 sum to fp32, which gives exactly the fp32 sum (double rounding of an
// addition is harmless when 53 >= 2 * 24 + 2).
#ifndef TEXFILTER_SAT_BUILD_GLSL
#define TEXFILTER_SAT_BUILD_GLSL

#include "color.glsl"
#include "sat_lookup.glsl"

layout(constant_id = SPEC_SAT_ENCODING) const uint ENCODING = SAT_ENCODING_U32;
layout(constant_id = SPEC_SAT_SOURCE) const uint SOURCE = SAT_SOURCE_UNORM8;

layout(push_constant) uniform Push { SatBuildPush pc; };

layout(buffer_reference, std430, buffer_reference_align = 16) buffer SatTableOut {
  SatHeader header;
  uvec4 words[];
};
layout(buffer_reference, std430, buffer_reference_align = 32) buffer SatScratch { dvec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer SatSrgbTable { uint v[]; };

const bool OFFSET = ENCODING == SAT_ENCODING_F32_OFFSET || ENCODING == SAT_ENCODING_F64_OFFSET;

uint satWidth() { return pc.size.x; }
uint satHeight() { return pc.size.y; }
uint satStrips() { return pc.size.z; }
SatTableOut satTable() { return SatTableOut(pc.table.xy); }
SatScratch satStripSums() { return SatScratch(pc.table.zw); }  // left carries: (row, strip), row-major
SatScratch satRowTotals() { return SatScratch(pc.totals.xy); }

// a + b in the table's arithmetic: fp64, or fp32 for the naive baseline.
dvec4 satAdd(dvec4 a, dvec4 b) {
  dvec4 s = a + b;
  return ENCODING == SAT_ENCODING_F32 ? dvec4(vec4(s)) : s;
}

#ifdef SAT_READS_SOURCE
layout(set = 0, binding = 0) uniform texture2D source_texture;

// The texel in stored units (SAT_SOURCE_*). UNORM fetches are code / 255 (or / 65535) rounded
// to fp32, so the rounding below recovers the code exactly. sRGB fetches come back decoded:
// re-encoding recovers the code (codes are 1/255 apart in sRGB space, the decode errs far less),
// then the shared table gives linear16, identical to the CPU twin's.
dvec4 satSourceValue(ivec2 p) {
  vec4 t = texelFetch(source_texture, p, 0);
  if (SOURCE == SAT_SOURCE_UNORM8) return dvec4(round(t * 255.0));
  if (SOURCE == SAT_SOURCE_UNORM16) return dvec4(round(t * 65535.0));
  if (SOURCE == SAT_SOURCE_SRGB8) {
    uvec3 code = uvec3(round(linearToSrgb(t.rgb) * 255.0));
    SatSrgbTable lut = SatSrgbTable(pc.totals.zw);
    return dvec4(lut.v[code.r], lut.v[code.g], lut.v[code.b], round(t.a * 255.0) * 257.0);
  }
  return dvec4(t);
}
#endif

// Writes S(corner) in the table's encoding. u32 keeps the low 32 bits (wrap-around).
void satStore(SatTableOut table, uvec2 corner, dvec4 s) {
  uint k = satEntryIndex(satWidth(), ENCODING, corner);
  if (ENCODING == SAT_ENCODING_U32) {
    table.words[k] = uvec4(u64vec4(s));
  } else if (ENCODING == SAT_ENCODING_U64) {
    u64vec4 u = u64vec4(s);
    table.words[k] = uvec4(unpackUint2x32(u.x), unpackUint2x32(u.y));
    table.words[k + 1u] = uvec4(unpackUint2x32(u.z), unpackUint2x32(u.w));
  } else if (ENCODING == SAT_ENCODING_F64_OFFSET) {
    table.words[k] = uvec4(unpackDouble2x32(s.x), unpackDouble2x32(s.y));
    table.words[k + 1u] = uvec4(unpackDouble2x32(s.z), unpackDouble2x32(s.w));
  } else {
    table.words[k] = floatBitsToUint(vec4(s));
  }
}

#endif
