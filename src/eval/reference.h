// The benchmark's ground truth: each pixel the box-filtered integral of the texture (level 0,
// bilinear) over the pixel's pre-image, on the device (shaders/include/reference_pixel.glsl). Pixels
// minified along the texture's rows (2D textures) are integrated exactly along texture rows
// (row-prefix tables, texture/row_prefix_builder) and sampled only across them, stratified; the
// others (magnified, 1D/3D, near the horizon) by stratified jittered supersampling of the area. Four nested passes:
// pass 0 alone is the K-sample estimate, all four the 4K one; their difference is the convergence check. The sample
// count follows each pixel's footprint, so extreme minification gets thousands of samples and magnification few.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "eval/gbuffer_pass.h"
#include "eval/image_metrics.h"
#include "render/scene_renderer.h"

namespace tf {

struct ReferenceOptions {
  uint32_t min_samples = 256;        // K per pixel at least (rounded up to a square grid)
  float density = 1.0f;              // K strata per texel along each edge of the pre-image
  uint32_t max_axis = 256;           // K strata per axis at most (4095 at most)
  double samples_per_draw = 8e6;     // splits the work into draws (progress, no long stalls)
  uint32_t rows_per_stratum = 8;     // rows estimator: v samples per stratum of the strata rule above
  bool area_only = false;            // every pixel by area samples (the estimator before the rows)
  bool rows_always = false;          // rows wherever they apply, at their own count (no cost budget, no choice)
  bool no_rectangle = false;         // rows without the inner rectangle's exact integral (tests)
  bool rows_at_any_scale = false;    // the rows even where they cannot pay their fixed costs (rowsPayTheirFixedCosts)
  std::ostream* progress = nullptr;  // a progress bar goes here (when it is a terminal)
  std::string label;                 // shown before the bar
};

struct ReferenceImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> rgba;        // 4K samples: all passes (linear, row 0 at the top; alpha 1)
  std::vector<float> first_pass;  // K samples: pass 0 alone
  uint32_t min_axis = 0;          // strata per axis at least
  uint64_t covered_pixels = 0;    // pixels an object covers (G-buffer)
  double mean_samples = 0;        // K per covered pixel, mean over them (valid samples)
  double max_samples = 0;         // K of the pixel with the most
  double min_samples = 0;         // K of the pixel with the fewest (a row counts as one sample)
  uint64_t total_samples = 0;     // all passes, all pixels
  uint32_t draws = 0;
  double seconds = 0;               // wall clock of all draws and the row-prefix tables' builds
  double table_seconds = 0;         // the row-prefix tables' builds alone
  uint32_t row_tables = 0;          // row-prefix tables built (per 2D texture whose pixels the plan gives rows)
  uint64_t row_pixels_planned = 0;  // covered pixels the host's plan expects to take the rows
  uint64_t row_pixels_below_fixed_costs = 0;  // a few row pixels below their fixed costs: area samples
  double row_replaced_area_samples = 0;  // the area samples (all passes) of the pixels the plan first gave the rows
  double row_fixed_costs = 0;            // the rows' fixed costs for them, in area samples (rowsPayTheirFixedCosts)
  uint64_t row_box_pixels = 0;           // pixels of their boxes, where the rows' pipeline draws
  uint32_t row_boxes = 0;                // how many boxes (one draw of every object each)
  std::vector<bool> row_plan;            // per pixel (row-major): the plan lets it take the rows (ReferenceRowMask)
  uint64_t non_finite = 0;               // covered pixels of the 4K image with a NaN/Inf channel
  ImageMetrics k_vs_4k;                  // first_pass against rgba over the covered pixels
};

// The rows' fixed costs, in area samples (measured on lavapipe, 2 threads,
// docs/notebook/2026-12-ground-truth-rows.md, "The rows' fixed costs"): a
// texture's row-prefix table and column sums take about 4-8 per texel to build, the rows' pipeline
// about 3.2e7 to compile (0.44 s). Where the plan gives the rows only a few pixels (at most
// kRowsFewPixelsShare of the covered ones), it keeps them only if the area samples they replace (the
// planned pixels' strata, all passes) cost at least as much as that: a few row pixels beside many
// area samples (a grazing plane's pixels by its horizon) cost more with the rows than without, and
// their area samples' noise weighs little in the image's. More pixels keep the rows whatever they
// cost: a small image of minified pixels only would not converge without them.
inline constexpr double kRowTableCostPerTexel = 8.0;
inline constexpr double kRowPipelineCost = 3.2e7;
inline constexpr double kRowsFewPixelsShare = 0.01;
double rowFixedCosts(double table_texels);
bool rowsPayTheirFixedCosts(double replaced_area_samples, double table_texels);

// `gbuffer` (of the same renderer) gives the coverage mask and the footprints the work is planned
// from; the shader computes its own exact footprint. The row-prefix tables are built with the
// renderer's device and shader library.
ReferenceImage renderReference(SceneRenderer& renderer, const GBuffer& gbuffer, const ReferenceOptions& options);

// Covered pixels of the G-buffer (object >= 0).
std::vector<bool> coverageMask(const GBuffer& gbuffer);

}  // namespace tf
