// Reads a summed-area table built by src/texture/sat_builder.cpp: box sums and box means over
// integer texel-corner boxes, for the `sat` filter mode, the tests and `texfilter sat-accuracy`.
// Its CPU twin (an exact reference) is src/texture/sat_reference.cpp.
//
// Layout. One storage buffer, reached by device address (a table of a 4096x4096 RGBA texture is
// 268 MB or more, beyond maxStorageBufferRange, 128 MiB on lavapipe), viewed as uvec4 words:
//   words[0..3]  SatHeader (sat_types.h): size, encoding, source, per-channel offset and range.
//   then (W+1) x (H+1) entries, row-major: entry (i, j), 0 <= i <= W, 0 <= j <= H, is
//   S(i, j) = the sum over texels x < i, y < j of each RGBA channel. Row 0 and column 0 are zero,
//   so every box needs exactly four entries and no edge cases. An entry is one uvec4 word
//   (u32, f32 encodings) or two (u64, f64: words (lo, hi) pairs of R, G | B, A, little-endian),
//   at words[SAT_HEADER_WORDS + (j * (W + 1) + i) * wordsPerEntry].
//
// Encoding. The table sums "stored units" (SatHeader::size.w): 8-bit and 16-bit codes, linear16
// for sRGB textures, or the float value, minus the per-channel offset (0 unless *_OFFSET), both
// in stored units; value = stored / range (range 255, 65535 or 1: exact in fp32, unlike 1/255).
//   U32         exact prefix sums mod 2^32. The four-term box sum is done in uint arithmetic,
//               which wraps, so it is exact whenever the box sum itself is below 2^32: the
//               builder picks u32 only when the whole image's sum is (8-bit: W*H <= 16843009,
//               16-bit and sRGB linear16: W*H <= 65537).
//   U64         exact prefix sums in uint64 (the rest of the integer tables).
//   F32         naive fp32 prefix sums of the values: the baseline the other two are measured
//               against (fp32 arithmetic, no offset).
//   F32_OFFSET  prefix sums of (value - offset), offset = the per-channel image mean (computed
//               on the GPU), accumulated in fp64 and rounded once to fp32.
//   F64_OFFSET  the same, kept in fp64 (the default for half/float textures).
//
// A box is [lo, hi): texels lo.x <= x < hi.x, lo.y <= y < hi.y (texel corners; y is the texel
// row, row 0 first). The lecture's "(S(ur) - S(ll,ur) - S(ur,ll) + S(ll)) / area" reads here
//   sum = S(hi.x, hi.y) - S(lo.x, hi.y) - S(hi.x, lo.y) + S(lo.x, lo.y),  mean = sum / area.
// Corners are clamped to [0, W] x [0, H]; wrap modes are the caller's business. An empty box has
// mean 0.
//
// Needs shaderInt64 and shaderFloat64 (both on lavapipe) and bufferDeviceAddress. The includer
// enables GL_EXT_buffer_reference, GL_EXT_buffer_reference_uvec2 and
// GL_EXT_shader_explicit_arithmetic_types_int64 before including this file.
#ifndef TEXFILTER_SAT_LOOKUP_GLSL
#define TEXFILTER_SAT_LOOKUP_GLSL

#include "sat_types.h"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer SatTableRef {
  SatHeader header;
  uvec4 words[];  // entries; words[k] is buffer word SAT_HEADER_WORDS + k
};

uint satEntryWords(uint encoding) {
  return (encoding == SAT_ENCODING_U64 || encoding == SAT_ENCODING_F64_OFFSET) ? 2u : 1u;
}

// Index into SatTableRef::words (that is, after the header) of corner entry `corner`.
uint satEntryIndex(uint width, uint encoding, uvec2 corner) {
  return (corner.y * (width + 1u) + corner.x) * satEntryWords(encoding);
}

u64vec4 satUnpackU64(uvec4 a, uvec4 b) {
  return u64vec4(packUint2x32(a.xy), packUint2x32(a.zw), packUint2x32(b.xy), packUint2x32(b.zw));
}

dvec4 satUnpackF64(uvec4 a, uvec4 b) {
  return dvec4(packDouble2x32(a.xy), packDouble2x32(a.zw), packDouble2x32(b.xy), packDouble2x32(b.zw));
}

// Read the header whole, once (satHeader) and pass it on: lavapipe (Mesa 22.3) returned the
// wrong component when size.xy and size.z were read separately through a buffer reference.
SatHeader satHeader(SatTableRef table) { return table.header; }

// The box sum in stored units, before offset and range: exact for u32 and u64 tables.
dvec4 satBoxSumStored(SatTableRef table, SatHeader header, uvec2 lo, uvec2 hi) {
  uvec4 info = header.size;
  uvec2 size = info.xy;
  uint encoding = info.z;
  hi = min(hi, size);
  lo = min(lo, hi);
  uint words = satEntryWords(encoding);
  uint ur = satEntryIndex(size.x, encoding, hi);                   // S(hi.x, hi.y)
  uint ul = satEntryIndex(size.x, encoding, uvec2(lo.x, hi.y));    // S(lo.x, hi.y)
  uint lr = satEntryIndex(size.x, encoding, uvec2(hi.x, lo.y));    // S(hi.x, lo.y)
  uint ll = satEntryIndex(size.x, encoding, lo);                   // S(lo.x, lo.y)
  if (encoding == SAT_ENCODING_U32) {
    uvec4 s = (table.words[ur] - table.words[ul]) - (table.words[lr] - table.words[ll]);  // wraps
    return dvec4(s);
  }
  if (encoding == SAT_ENCODING_U64) {
    u64vec4 a = satUnpackU64(table.words[ur], table.words[ur + 1u]);
    u64vec4 b = satUnpackU64(table.words[ul], table.words[ul + 1u]);
    u64vec4 c = satUnpackU64(table.words[lr], table.words[lr + 1u]);
    u64vec4 d = satUnpackU64(table.words[ll], table.words[ll + 1u]);
    return dvec4((a - b) - (c - d));
  }
  if (encoding == SAT_ENCODING_F64_OFFSET) {
    dvec4 a = satUnpackF64(table.words[ur], table.words[ur + 1u]);
    dvec4 b = satUnpackF64(table.words[ul], table.words[ul + 1u]);
    dvec4 c = satUnpackF64(table.words[lr], table.words[lr + 1u]);
    dvec4 d = satUnpackF64(table.words[ll], table.words[ll + 1u]);
    return (a - b) - (c - d);
  }
  // F32, F32_OFFSET: fp32 entries are exact in fp64, so the only error is the entries' own.
  dvec4 a = dvec4(uintBitsToFloat(table.words[ur]));
  dvec4 b = dvec4(uintBitsToFloat(table.words[ul]));
  dvec4 c = dvec4(uintBitsToFloat(table.words[lr]));
  dvec4 d = dvec4(uintBitsToFloat(table.words[ll]));
  return (a - b) - (c - d);
}

double satBoxArea(SatHeader header, uvec2 lo, uvec2 hi) {
  uvec4 info = header.size;
  hi = min(hi, info.xy);
  lo = min(lo, hi);
  return double(hi.x - lo.x) * double(hi.y - lo.y);
}

// The box sum in value units (normalized for UNORM, linear for sRGB, the values for float):
// (stored sum + area * offset) / range.
dvec4 satBoxSum(SatTableRef table, uvec2 lo, uvec2 hi) {
  SatHeader h = satHeader(table);
  return (satBoxSumStored(table, h, lo, hi) + satBoxArea(h, lo, hi) * dvec4(h.offset)) / dvec4(h.range);
}

// The box mean in value units, in fp64 (what the accuracy measurements read).
dvec4 satBoxMeanPrecise(SatTableRef table, uvec2 lo, uvec2 hi) {
  SatHeader h = satHeader(table);
  double area = satBoxArea(h, lo, hi);
  if (area == 0.0) return dvec4(0.0);
  return (satBoxSumStored(table, h, lo, hi) / area + dvec4(h.offset)) / dvec4(h.range);
}

// The box mean in value units: what a filter returns.
vec4 satBoxMean(SatTableRef table, uvec2 lo, uvec2 hi) { return vec4(satBoxMeanPrecise(table, lo, hi)); }

#endif
