#version 460
// Custom `sat`: summed-area-table filtering. The footprint's axis-aligned bounding box in texels
// (half extents 0.5 * (|dx| + |dy|) per axis, at least half a texel, so magnification is
// bilinear) is integrated over the box-reconstructed texture with the lecture's formula
// (S(ur) - S(ll,ur) - S(ur,ll) + S(ll)) / area, at sub-texel corners: the integral I(x, y) from
// the origin is bilinear in (x, y) inside a texel, so each real corner is the bilinear blend of
// four integer corners. Wrap modes become per-axis prefix terms of the table: repeat
// F(x) = q F(W) + F(r); mirrored F(x) = 2q F(W) + F(r), or (2q+2) F(W) - F(2W - r) in the
// mirrored half; clamp to edge extends the edge texels; clamp to border adds the border colour
// times the area outside. Precision: the box is first moved by whole periods next to the origin
// (exact), entries are exact in fp64 (u32/u64/f64 tables), and the table's per-channel offset is
// added back as offset x area. The table reads are bounded whatever the footprint (16 integer
// corners, at most 4 prefix terms each), not constant: boxes spanning whole periods need all four.
// CPU twin: src/filters/sat_filter.cpp.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "footprint.glsl"
#include "sat_lookup.glsl"

// F(x) = w0 G(p0) + w1 G(p1) for an integer x: the integral of the wrapped axis over [0, x) as
// prefix integrals G(p) over [0, p) inside the texture, 0 <= p <= size.
struct Terms {
  double w0, w1;
  int p0, p1;
};

int floorDiv(int a, int b) {
  int q = a / b;
  return (a - q * b < 0) ? q - 1 : q;
}

Terms prefixTerms(int x, int size, uint mode) {
  Terms t = Terms(1.0, 0.0, 0, 0);
  if (mode == WRAP_REPEAT) {
    int q = floorDiv(x, size);
    t = Terms(double(q), 1.0, size, x - q * size);
  } else if (mode == WRAP_MIRRORED_REPEAT) {
    int q = floorDiv(x, 2 * size);
    int r = x - q * 2 * size;
    t = r <= size ? Terms(double(2 * q), 1.0, size, r) : Terms(double(2 * q + 2), -1.0, size, 2 * size - r);
  } else if (mode == WRAP_CLAMP_TO_EDGE) {
    if (x < 0) t = Terms(double(x), 0.0, 1, 0);  // x times the first texel
    else if (x <= size) t = Terms(1.0, 0.0, x, 0);
    else t = Terms(double(1 + x - size), double(size - x), size, size - 1);  // G(W) + (x-W)(G(W) - G(W-1))
  } else {
    t = Terms(1.0, 0.0, clamp(x, 0, size), 0);  // the inside; the border is added by area
  }
  return t;
}

// The inside length of [0, x) on a clamp-to-border axis (x itself on the other modes).
double insideLength(double x, int size, uint mode) {
  return mode == WRAP_CLAMP_TO_BORDER ? clamp(x, 0.0, double(size)) : x;
}

// The table's encoding, fixed per pipeline (the renderer makes one per object's table).
layout(constant_id = SPEC_SAT_TABLE_ENCODING) const uint TABLE_ENCODING = SAT_ENCODING_U32;

dvec4 entryStored(SatTableRef table, SatHeader header, int x, int y) {
  const uint encoding = TABLE_ENCODING;
  uint k = satEntryIndex(header.size.x, encoding, uvec2(x, y));
  if (encoding == SAT_ENCODING_U32) return dvec4(table.words[k]);
  if (encoding == SAT_ENCODING_U64) return dvec4(satUnpackU64(table.words[k], table.words[k + 1u]));
  if (encoding == SAT_ENCODING_F64_OFFSET) return satUnpackF64(table.words[k], table.words[k + 1u]);
  return dvec4(uintBitsToFloat(table.words[k]));
}

// I(x, y) in value units at an integer corner: the integral of the wrapped texture over
// [0, x) x [0, y) (negative x or y integrate backwards).
dvec4 integerCorner(SatTableRef table, SatHeader header, ivec2 c, ivec2 size) {
  Terms tx = prefixTerms(c.x, size.x, WRAP_X);
  Terms ty = prefixTerms(c.y, size.y, WRAP_Y);
  dvec4 stored = dvec4(0.0);
  if (tx.w0 != 0.0 && ty.w0 != 0.0) stored += tx.w0 * ty.w0 * entryStored(table, header, tx.p0, ty.p0);
  if (tx.w0 != 0.0 && ty.w1 != 0.0) stored += tx.w0 * ty.w1 * entryStored(table, header, tx.p0, ty.p1);
  if (tx.w1 != 0.0 && ty.w0 != 0.0) stored += tx.w1 * ty.w0 * entryStored(table, header, tx.p1, ty.p0);
  if (tx.w1 != 0.0 && ty.w1 != 0.0) stored += tx.w1 * ty.w1 * entryStored(table, header, tx.p1, ty.p1);
  double ix = insideLength(double(c.x), size.x, WRAP_X), iy = insideLength(double(c.y), size.y, WRAP_Y);
  double inside = ix * iy, area = double(c.x) * double(c.y);
  return (stored + inside * dvec4(header.offset)) / dvec4(header.range) + (area - inside) * dvec4(scene.border_color);
}

// I at a real corner: bilinear in the corner inside a texel.
dvec4 realCorner(SatTableRef table, SatHeader header, dvec2 p, ivec2 size) {
  dvec2 base = floor(p);
  dvec2 f = p - base;
  ivec2 i = ivec2(base);
  dvec4 c00 = integerCorner(table, header, i, size);
  dvec4 c10 = integerCorner(table, header, i + ivec2(1, 0), size);
  dvec4 c01 = integerCorner(table, header, i + ivec2(0, 1), size);
  dvec4 c11 = integerCorner(table, header, i + ivec2(1, 1), size);
  return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}

// Whole periods to move the box by (exact): the box's low corner lands in [0, period).
double periodShift(double lo, int size, uint mode) {
  if (mode == WRAP_REPEAT) return floor(lo / double(size)) * double(size);
  if (mode == WRAP_MIRRORED_REPEAT) return floor(lo / double(2 * size)) * double(2 * size);
  return 0.0;
}

void main() {
  Footprint f = pixelFootprint();
  SatTableRef table = SatTableRef(uvec2(draw.param0, draw.param1));  // this object's table
  SatHeader header = satHeader(table);
  ivec2 size = ivec2(header.size.xy);
  // The bounding box of the parallelogram +-dx/2 +-dy/2, at least one texel wide, at most
  // SAT_MAX_HALF_EXTENT (2^20) texels either side.
  dvec2 half_extent = clamp(0.5 * (abs(dvec2(f.dx.xy)) + abs(dvec2(f.dy.xy))), dvec2(0.5), dvec2(SAT_MAX_HALF_EXTENT));
  dvec2 centre = dvec2(f.coord.xy) * dvec2(size);
  dvec2 lo = centre - half_extent, hi = centre + half_extent;
  dvec2 shift = dvec2(periodShift(lo.x, size.x, WRAP_X), periodShift(lo.y, size.y, WRAP_Y));
  lo -= shift;
  hi -= shift;
  dvec4 sum = realCorner(table, header, hi, size) - realCorner(table, header, dvec2(lo.x, hi.y), size) -
              realCorner(table, header, dvec2(hi.x, lo.y), size) + realCorner(table, header, lo, size);
  dvec2 extent = hi - lo;
  out_color = shade(vec4(sum / (extent.x * extent.y)));
}
