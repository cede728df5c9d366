// The per-draw parameters of the ground-truth pass (shaders/eval/reference.frag and
// reference_rows.frag), shared by C++ (src/eval/reference.cpp) and GLSL: its push block
// ReferencePush, so each of its two pipelines serves every pass and band. strataAlong and
// rowsConvergeFaster are the shader's, and the host's when it plans the draws. The push block
// holds the address of a ReferenceDirectory: per object its texture's row-prefix table
// (shaders/include/row_prefix_types.h), indexed by object_index.
#ifndef TEXFILTER_REFERENCE_TYPES_H
#define TEXFILTER_REFERENCE_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
#include <algorithm>
#include <cmath>
namespace tf::gpu {
using std::ceil;
using std::floor;
using std::log2;
using std::min;
using std::isnan;
using std::max;
using dvec2 = glm::dvec2;
using glm::abs;
using glm::length;
#endif

// Each stratum of a pixel's K-sample design is split into sub-strata (2x2 for the area samples,
// four along v for the rows); pass p takes one of them (a random one per stratum), so pass 0
// alone is a stratified estimate with K samples and the four passes together one with 4K.
#define REFERENCE_PASSES 4

// Strata per axis at most: the shader's per-stratum seed (row * 4096 + column) is unique below it.
#define REFERENCE_MAX_AXIS 4095

// The pass's push constants (in place of DrawPush; object_index first, where scene.vert reads it).
struct ReferencePush {
  uint object_index;  // set per object by the renderer
  uint pass_index;    // 0 .. REFERENCE_PASSES-1: which sub-stratum of each stratum
  uint band;          // this draw takes the stratum rows j = band (mod bands)
  uint bands;
  uint min_axis;  // strata per axis at least (1 .. REFERENCE_MAX_AXIS)
  uint max_axis;  // strata per axis at most (min_axis .. REFERENCE_MAX_AXIS)
  float density;  // strata per texel along an edge of the pre-image
  uint rows_per_stratum;  // rows estimator: v samples per stratum of the strata rule above
  uint flags;             // REFERENCE_FLAG_*
  uint directory_lo;      // the ReferenceDirectory's address (low, high words)
  uint directory_hi;
  uint row_mask_lo;  // the ReferenceRowMask's address (low, high words; 0: no pixel takes the rows)
  uint row_mask_hi;
  uint row_mask_width;  // pixels per image row of the mask
};

// The host's plan, one bit per pixel (p = y * row_mask_width + x): the pixels that may take the
// rows, bit rowMaskBit(p) of word rowMaskWord(p). The host sets them, the shader looks at its bit
// before any of the rows' fp64 set-up.
SHARED_FUNCTION uint rowMaskWord(uint pixel) { return pixel >> 5; }
SHARED_FUNCTION uint rowMaskBit(uint pixel) { return 1u << (pixel & 31u); }

// ReferencePush::flags (every pixel by the area samples, the estimator before the rows, is
// eval/reference.frag alone instead, without a row mask)
// Rows wherever they apply, at their own count (rows_per_stratum per stratum), without the cost budget
// and the variance model's choice (the unbiasedness tests; tools/reference_row_cost.py).
#define REFERENCE_FLAG_ROWS_ALWAYS 1u
// The rows without the inner rectangle's control variate (innerRect), at their full count (tests:
// what the rectangle buys).
#define REFERENCE_FLAG_NO_RECTANGLE 2u

// The row estimator (reference_pixel.glsl): row segments spanning at most this many texel intervals
// are integrated from the texels themselves (any wrap mode, no table); longer ones from the table.
#define REFERENCE_LOCAL_TEXELS 3
// A pixel takes the rows only while its depth (1/w) varies by at most this factor over it; closer
// to the horizon its pre-image is huge and it takes area samples.
#define REFERENCE_ROWS_MAX_DEPTH_RATIO 8.0
// Perspective: the weight (screen area per texel area) varies along a row; the row is cut into
// pieces, ceil(relative variation x this) of them, at most REFERENCE_ROWS_MAX_PIECES.
#define REFERENCE_ROWS_PIECES_PER_VARIATION 8.0
#define REFERENCE_ROWS_MAX_PIECES 16
// Rows along which rho varies less than this (relative) skip the residual sample: it is below
// 1e-7 of the row's value.
#define REFERENCE_ROWS_MIN_VARIATION 1e-7

// What a row (two texel rows' exact integrals, the weight, the residual) costs in area samples,
// measured on lavapipe by tools/reference_row_cost.py (docs/notebook/2026-12-ground-truth-rows.md,
// "What a row costs"): about 16 while the area samples' texels stay in the cache (pre-images of up to
// REFERENCE_ROW_COST_CACHED_TEXELS texels), about 9 once they miss it
// (REFERENCE_ROW_COST_UNCACHED_TEXELS and more), log-linear between. A pixel takes at most as many
// rows as cost what its area samples would (rowBudget).
#define REFERENCE_ROW_COST_CACHED 16.0
#define REFERENCE_ROW_COST_UNCACHED 9.0
#define REFERENCE_ROW_COST_CACHED_TEXELS 1024.0
#define REFERENCE_ROW_COST_UNCACHED_TEXELS 16384.0
// Pixels whose pre-image spans fewer texels along the rows take the area samples (at
// magnification the area samples converge as fast, for less).
#define REFERENCE_ROWS_MIN_TEXELS 4.0
// Where an inner rectangle (reference_pixel.glsl, innerRect), integrated exactly, holds at least
// REFERENCE_RECT_MIN_SHARE of the pre-image's area, its rows estimate only the residual and the pixel
// takes REFERENCE_RECT_ROWS_DIVISOR times fewer rows (12 at least).
#define REFERENCE_RECT_MIN_SHARE 0.8
#define REFERENCE_RECT_ROWS_DIVISOR 2
// The variance model that picks between the rows and the area samples per pixel (reference_pixel.glsl,
// rowsConvergeFaster) takes the rows where their modelled variance is below this many times the
// area samples'.
#define REFERENCE_ROWS_FAVOUR 1.0

struct ReferenceObject {
  uvec4 table;    // xy: row-prefix table address (0: none), z: width, w: height (texels)
  uvec4 columns;  // xy: its column sums' address (row_prefix_types.h), zw: 0
};

// A row's cost in area samples for a pixel whose pre-image covers `texel_area` texels of level 0.
SHARED_FUNCTION float rowCost(float texel_area) {
  float lo = log2(REFERENCE_ROW_COST_CACHED_TEXELS), hi = log2(REFERENCE_ROW_COST_UNCACHED_TEXELS);
  float t = (log2(max(texel_area, 1.0f)) - lo) / (hi - lo);
  if (!(t > 0.0f)) t = 0.0f;  // NaN too: the cached cost
  t = min(t, 1.0f);
  return float(REFERENCE_ROW_COST_CACHED) + (float(REFERENCE_ROW_COST_UNCACHED) - float(REFERENCE_ROW_COST_CACHED)) * t;
}

// Rows an nx x ny pixel may take for the time of its area samples.
SHARED_FUNCTION int rowBudget(int nx, int ny, float texel_area) {
  return int(floor(float(nx) * float(ny) / rowCost(texel_area)));
}

// Strata along an edge of `texels` texels of the pre-image: texels * density, within [lo, hi].
SHARED_FUNCTION int strataAlong(float texels, int lo, int hi, float density) {
  float want = texels * density;
  if (isnan(want)) return lo;
  if (!(want < float(hi))) return hi;
  return max(lo, int(ceil(want)));
}

// Strata of an nx x ny grid over the pixel that a line of constant texel coordinate crosses, for a
// coordinate with screen gradient g (texels per pixel along x, y): the line through the centre.
SHARED_FUNCTION double stratumCrossings(dvec2 g, int nx, int ny) {
  double len = length(g);
  if (!(len > 0.0)) return double(max(nx, ny));
  dvec2 t = abs(dvec2(-g.y, g.x)) / len;
  return (double(nx) * t.x + double(ny) * t.y) / max(t.x, t.y);
}

// Whether the rows' estimate converges faster than the area samples' for this pixel (both are
// unbiased: the choice follows the geometry alone). The model: the texture's edges, as many per
// texel across v as across u. An edge along a texel row (v = const) falls into the strata it
// crosses, each adding its share squared to the variance: the area samples' nx x ny strata give
// (V cells_v + U cells_u) / (nx ny)^2 (cells_v: the strata a texel row crosses, from the centre's
// Jacobian; V, U: the pre-image's extents); the rows integrate along u exactly and an edge along a
// row falls into one of their N strata along v: E V / N^2, where E >= 1 is what the strata, uniform
// in v rather than in the screen, cost under perspective ((d^2 + d + 1) / 3d for a depth ratio d
// along v). The shader decides per pixel; the host, planning the draws, asks with a depth ratio of 1
// (penalty 1). Long thin pre-images along v (near the horizon) favour the area samples: their many
// strata across the sliver share each edge. So do pre-images whose area strata are narrower than a
// texel along u (below).
SHARED_FUNCTION bool rowsConvergeFaster(vec4 jacobian, int nx, int ny, int rows, double u_extent, double v_extent, double depth_ratio) {
  double cells_v = stratumCrossings(dvec2(jacobian.y, jacobian.w), nx, ny);
  double cells_u = stratumCrossings(dvec2(jacobian.x, jacobian.z), nx, ny);
  double area = double(nx) * double(ny), d = max(depth_ratio, 1.0);
  // Only where the area strata are a texel wide or more along u (U cells_u / (nx ny), their width
  // across an edge of constant u): narrower ones see the bilinear reconstruction's ramps as nearly
  // linear and resolve them, so the rows' exact integral along u buys little; on random scenes
  // (tools/reference_choice_check.py) the rows lost there more often than they won.
  if (u_extent * cells_u < area) return false;
  double penalty = (d * d + d + 1.0) / (3.0 * d);
  return penalty * v_extent * area * area <
         REFERENCE_ROWS_FAVOUR * double(rows) * double(rows) * (v_extent * cells_v + u_extent * cells_u);
}

#ifdef __cplusplus
}  // namespace tf::gpu
#endif
#endif
