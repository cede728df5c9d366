// Constants and structs of the summed-area tables, shared by C++ (src/texture/sat_builder.*) and
// GLSL (shaders/texture/sat_*.comp, shaders/include/sat_lookup.glsl), so the two never drift
// apart. Same rules as shared_types.h: only vec4/uvec4 members, so every layout agrees.
#ifndef TEXFILTER_SAT_TYPES_H
#define TEXFILTER_SAT_TYPES_H

#ifdef __cplusplus
#include "shared_types.h"
namespace tf::gpu {
#endif

// What a table entry holds (SatHeader::size.z). sat_lookup.glsl explains each.
#define SAT_ENCODING_U32 0         // exact integer prefix sums mod 2^32, one uvec4 per entry
#define SAT_ENCODING_U64 1         // exact integer prefix sums, two uvec4 (lo/hi words) per entry
#define SAT_ENCODING_F32 2         // naive baseline: fp32 sums of the values, fp32 entries
#define SAT_ENCODING_F32_OFFSET 3  // sums of (value - offset) in fp64, rounded to fp32 entries
#define SAT_ENCODING_F64_OFFSET 4  // sums of (value - offset) in fp64, fp64 entries

// What the table sums for each texel format (SatHeader::size.w): the "stored units".
#define SAT_SOURCE_UNORM8 0   // the 8-bit code 0..255
#define SAT_SOURCE_SRGB8 1    // linear16: round(srgbToLinear(code / 255) * 65535), alpha code * 257
#define SAT_SOURCE_UNORM16 2  // the 16-bit code 0..65535
#define SAT_SOURCE_FLOAT 3    // the half or float value itself

// Texels per row segment ("strip") that one invocation of the build passes owns.
#define SAT_STRIP_WIDTH 8
// sat.frag and its CPU twin (src/filters/sat_filter.cpp) clamp the half extent of a pixel's box
// to 2^20 texels: far beyond any texture, and it keeps the corners within int range.
#define SAT_MAX_HALF_EXTENT 1048576.0
// uvec4 words before entry (0, 0): the header.
#define SAT_HEADER_WORDS 4

// Specialization constant ids of the build passes.
#define SPEC_SAT_ENCODING 0
#define SPEC_SAT_SOURCE 1

#define SAT_QUERY_GROUP_SIZE 64

// The first 64 bytes of every table buffer.
struct SatHeader {
  uvec4 size;    // x: width, y: height (texels), z: SAT_ENCODING_*, w: SAT_SOURCE_*
  vec4 offset;   // per channel, stored units: subtracted before summing (0 unless *_OFFSET)
  vec4 range;    // per channel: stored units per value unit (255, 65535 or 1): value = stored / range
  uvec4 pitch;   // x: entries per table row (width + 1), y: uvec4 words per entry (1 or 2)
};

// Push constants of the build passes; addresses are (low, high) word pairs.
struct SatBuildPush {
  uvec4 size;       // x: width, y: height, z: strips per row (ceil(width / SAT_STRIP_WIDTH))
  uvec4 table;      // xy: table buffer address, zw: left carries (scratch, per row and strip) address
  uvec4 totals;     // xy: row totals (scratch) address, zw: sRGB linear16 table (256 uints) address
};

// Push constants of sat_query.comp (tests, `texfilter sat-accuracy`).
struct SatQueryPush {
  uvec4 table;   // xy: table address, zw: boxes address (uvec4 lo.x, lo.y, hi.x, hi.y each)
  uvec4 result;  // xy: results address (two dvec4 per box: stored sum, mean), z: box count
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
