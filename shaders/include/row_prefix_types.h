// The row-prefix table of a 2D texture's level 0 (shaders/texture/row_prefix.comp,
// src/texture/row_prefix_builder.*), shared by C++ and GLSL. Per row j, entry n (0..W) at
// j * (W + 1) + n holds in fp64 RGBA the integral over x in [0.5, n + 0.5] (texels) of the row's
// linear interpolation through the texel centres, repeat-wrapped: G[0] = 0, G[n + 1] = G[n] +
// (t[n] + t[(n + 1) mod W]) / 2, so G[W] is one period. With it the exact integral of the row over
// any interval is two lookups (shaders/include/reference_pixel.glsl).
#ifndef TEXFILTER_ROW_PREFIX_TYPES_H
#define TEXFILTER_ROW_PREFIX_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
namespace tf::gpu {
#endif

#define ROW_PREFIX_GROUP_SIZE 8
#define ROW_PREFIX_ENTRY_BYTES 32  // one dvec4

// The index of row j's entry n (0..width) in the table.
SHARED_FUNCTION uint rowPrefixEntry(uint width, uint j, uint n) { return j * (width + 1u) + n; }

struct RowPrefixPush {
  uvec4 size;  // x: width, y: height, zw: table address (low, high)
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
