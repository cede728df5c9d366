// The row-prefix table of a 2D texture's level 0 (shaders/texture/row_prefix.comp,
// src/texture/row_prefix_builder.*), shared by C++ and GLSL. Per row j, entry n (0..W) at
// rowPrefixEntry(H, j, n) holds in fp64 RGBA the integral over x in [0.5, n + 0.5] (texels) of the
// row's linear interpolation through the texel centres, repeat-wrapped: G[0] = 0, G[n + 1] = G[n] +
// (t[n] + t[(n + 1) mod W]) / 2, so G[W] is one period. With it the exact integral of the row over
// any interval is two lookups (shaders/include/reference_pixel.glsl).
// Its column sums (shaders/texture/row_prefix_columns.comp), a second table: per column n, entry k
// (0..H) at columnPrefixEntry(H, k, n) holds S_k[n] = G_0[n] + ... + G_(k-1)[n], so the exact
// integral of the bilinear reconstruction over a rectangle between texel centres is a few lookups.
#ifndef TEXFILTER_ROW_PREFIX_TYPES_H
#define TEXFILTER_ROW_PREFIX_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
namespace tf::gpu {
#endif

#define ROW_PREFIX_GROUP_SIZE 8
#define ROW_PREFIX_ENTRY_BYTES 32  // one dvec4

// The index of row j's entry n (0..W) in the table of a texture `height` rows high: entry n of
// every row side by side. The reference's row integral reads rows j and j + 1 at the same n, which
// then share a cache line, as do its next rows a few texels away (stored row after row they were
// W + 1 entries apart; extreme_minification's reference took 0.83x the time,
// docs/notebook/2026-12-ground-truth-rows.md).
SHARED_FUNCTION uint rowPrefixEntry(uint height, uint j, uint n) { return n * height + j; }

// The index of column n's entry k (0..H) in the column sums: a column's entries side by side.
SHARED_FUNCTION uint columnPrefixEntry(uint height, uint k, uint n) { return n * (height + 1u) + k; }

struct RowPrefixPush {
  uvec4 size;     // x: width, y: height, zw: table address (low, high)
  uvec4 columns;  // xy: the column sums' address (low, high; row_prefix_columns.comp)
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
