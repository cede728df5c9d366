// Ground-truth rendering: builds the row-prefix tables and the draws' directory, plans the draws
// from the G-buffer footprints, runs the four nested passes band by band, and sums them in double
// on the host.
#include "eval/reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "core/errors.h"
#include "core/progress_bar.h"
#include "core/stop_request.h"
#include "reference_types.h"
#include "texture/row_prefix_builder.h"
#include "vk/device.h"

namespace tf {

namespace {

// The pipelines without and with the rows (shaders/include/reference_pixel.glsl).
constexpr const char* kReferenceShader = "eval/reference.frag";
constexpr const char* kReferenceRowsShader = "eval/reference_rows.frag";

// The rows' segments are at least REFERENCE_ROWS_MIN_TEXELS long, longer than the shader integrates
// without a table: a pixel takes the rows only where its object has one.
static_assert(REFERENCE_LOCAL_TEXELS - 1 < REFERENCE_ROWS_MIN_TEXELS);

// The shader's strata per axis (reference_types.h) for `texels` texels of the pre-image, and for
// the G-buffer's footprint edge.
double strataAlong(double texels, uint32_t lo, uint32_t hi, double density) {
  return gpu::strataAlong(float(texels), int(lo), int(hi), float(density));
}

double strataAlong(glm::vec3 edge, uint32_t lo, uint32_t hi, double density) {
  return strataAlong(glm::length(glm::dvec3(edge)), lo, hi, density);
}

// Where the rows' pipeline draws: the bounding boxes of the planned pixels in each tile of an 8 x 8
// grid over the image (at least 32 pixels a side), or their one bounding box where the tiles' boxes
// do not halve its area (each box is one more draw of every object). Inside a box the rows'
// pipeline discards the unplanned pixels.
std::vector<VkRect2D> rowBoxes(const std::vector<bool>& plan, uint32_t width, uint32_t height) {
  const uint32_t tile = std::max(32u, (std::max(width, height) + 7) / 8);
  const uint32_t tiles_x = (width + tile - 1) / tile, tiles_y = (height + tile - 1) / tile;
  struct Box {
    uint32_t x0 = UINT32_MAX, y0 = UINT32_MAX, x1 = 0, y1 = 0;
    void add(uint32_t x, uint32_t y) {
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x + 1);
      y1 = std::max(y1, y + 1);
    }
    bool empty() const { return x1 == 0; }
    uint64_t area() const { return empty() ? 0 : uint64_t(x1 - x0) * (y1 - y0); }
    VkRect2D rect() const { return {{int32_t(x0), int32_t(y0)}, {x1 - x0, y1 - y0}}; }
  };
  Box all;
  std::vector<Box> boxes(size_t(tiles_x) * tiles_y);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      if (plan[size_t(y) * width + x]) {
        all.add(x, y);
        boxes[size_t(y / tile) * tiles_x + x / tile].add(x, y);
      }
  if (all.empty()) return {};
  uint64_t tiled = 0;
  for (const Box& b : boxes) tiled += b.area();
  if (2 * tiled > all.area()) return {all.rect()};
  std::vector<VkRect2D> rects;
  for (const Box& b : boxes)
    if (!b.empty()) rects.push_back(b.rect());
  return rects;
}

}  // namespace

double rowFixedCosts(double table_texels) { return kRowTableCostPerTexel * table_texels + kRowPipelineCost; }

bool rowsPayTheirFixedCosts(double replaced_area_samples, double table_texels) {
  return replaced_area_samples >= rowFixedCosts(table_texels);
}

std::vector<bool> coverageMask(const GBuffer& gbuffer) {
  std::vector<bool> mask(size_t(gbuffer.width) * gbuffer.height);
  for (uint32_t y = 0; y < gbuffer.height; ++y)
    for (uint32_t x = 0; x < gbuffer.width; ++x) mask[size_t(y) * gbuffer.width + x] = gbuffer.object(x, y) >= 0;
  return mask;
}

ReferenceImage renderReference(SceneRenderer& renderer, const GBuffer& g, const ReferenceOptions& options) {
  const Device& device = renderer.device();
  ReferenceImage ref;
  auto start = std::chrono::steady_clock::now();
  ref.width = g.width;
  ref.height = g.height;
  const size_t pixels = size_t(g.width) * g.height;
  const std::vector<bool> mask = coverageMask(g);

  ref.min_axis =
      std::clamp(uint32_t(std::ceil(std::sqrt(double(options.min_samples)))), 1u, uint32_t(REFERENCE_MAX_AXIS));
  const uint32_t max_axis = std::clamp(options.max_axis, ref.min_axis, uint32_t(REFERENCE_MAX_AXIS));
  // Strata per texel, at least 1/16 (a pre-image of 16 texels gets one stratum per axis).
  const float density = std::max(options.density, 1.0f / 16.0f);

  const uint32_t rows_per_stratum = std::clamp(options.rows_per_stratum, 1u, 64u);

  // Which objects' pixels may take the rows: a 2D texture, repeat along x (the rows' segments of at
  // least REFERENCE_ROWS_MIN_TEXELS texels need the table).
  const SceneDesc& scene = renderer.scene();
  const size_t objects = scene.objects.size();
  std::vector<bool> may_take_rows(objects, false), row_objects(objects, false);
  for (size_t i = 0; i < objects; ++i)
    may_take_rows[i] =
        !options.area_only && scene.sampler.wrap[0] == WrapMode::Repeat && renderer.objectTexture(i).dimension == 2;

  // Plan: the pass-0 samples of every covered pixel, from the G-buffer's footprints, and which
  // pixels may take the rows (ref.row_plan, the shader's ReferenceRowMask; the shader, from the
  // pixel's exact corners, may still give a planned pixel the area samples).
  double per_pass = 0, planned_area = 0, planned_rows = 0;
  ref.row_plan.assign(pixels, false);
  for (uint32_t y = 0; y < g.height; ++y)
    for (uint32_t x = 0; x < g.width; ++x) {
      const int object = g.object(x, y);
      if (object < 0) continue;
      ++ref.covered_pixels;
      double nx = strataAlong(g.at(g.dx, x, y), ref.min_axis, max_axis, density);
      double ny = strataAlong(g.at(g.dy, x, y), ref.min_axis, max_axis, density);
      // The shader's row count, from the v extent of the pre-image's parallelogram.
      glm::dvec3 dx(g.at(g.dx, x, y)), dy(g.at(g.dy, x, y));
      double rows =
          double(rows_per_stratum) * strataAlong(std::abs(dx.y) + std::abs(dy.y), ref.min_axis, max_axis, density);
      if (!options.rows_always)
        rows = std::min(rows, double(gpu::rowBudget(int(nx), int(ny), float(std::abs(dx.x * dy.y - dx.y * dy.x)))));
      const bool by_rows =
          may_take_rows[size_t(object)] && std::abs(dx.x) + std::abs(dy.x) >= REFERENCE_ROWS_MIN_TEXELS &&
          rows >= ref.min_axis &&
          (options.rows_always ||
           gpu::rowsConvergeFaster(glm::vec4(dx.x, dx.y, dy.x, dy.y), int(nx), int(ny), int(rows),
                                   std::abs(dx.x) + std::abs(dy.x), std::abs(dx.y) + std::abs(dy.y), 1.0));
      row_objects[size_t(object)] = row_objects[size_t(object)] || by_rows;
      if (by_rows) {
        ref.row_plan[size_t(y) * g.width + x] = true;
        ++ref.row_pixels_planned;
        planned_area += nx * ny;
        // A row counts as two area samples here: the split only paces the draws (progress), and
        // the rows' pixels then take fewer, longer draws, repeating their set-up less often.
        planned_rows += 2.0 * rows;
      } else {
        per_pass += nx * ny;
      }
    }
  // A few row pixels (kRowsFewPixelsShare) against the rows' fixed costs (rowsPayTheirFixedCosts):
  // where they cannot pay them, every planned pixel takes the area samples, with no table and no
  // rows' pipeline.
  double table_texels = 0;
  std::set<std::string> row_textures;
  for (size_t i = 0; i < objects; ++i)
    if (row_objects[i] && row_textures.insert(renderer.objectTexture(i).name).second)
      table_texels += double(renderer.objectTexture(i).extent.width) * renderer.objectTexture(i).extent.height;
  ref.row_replaced_area_samples = double(REFERENCE_PASSES) * planned_area;
  ref.row_fixed_costs = ref.row_pixels_planned > 0 ? rowFixedCosts(table_texels) : 0.0;
  const bool few = double(ref.row_pixels_planned) <= kRowsFewPixelsShare * double(ref.covered_pixels);
  if (ref.row_pixels_planned > 0 && few && !options.rows_always && !options.rows_at_any_scale &&
      !rowsPayTheirFixedCosts(ref.row_replaced_area_samples, table_texels)) {
    ref.row_pixels_below_fixed_costs = ref.row_pixels_planned;
    ref.row_pixels_planned = 0;
    ref.row_plan.assign(pixels, false);
    row_objects.assign(objects, false);
    per_pass += planned_area;
  } else {
    per_pass += planned_rows;
  }
  // Row-prefix tables: one per 2D texture whose objects have pixels the plan gives the rows (none
  // where no pixel would take them: no build, and the shader's pixels all take the area samples).
  std::map<std::string, RowPrefixTable> tables;
  std::vector<gpu::ReferenceObject> entries(objects, gpu::ReferenceObject{});
  for (size_t i = 0; i < objects; ++i) {
    if (!row_objects[i]) continue;
    const GpuTexture& texture = renderer.objectTexture(i);
    auto it = tables.find(texture.name);
    if (it == tables.end()) {
      it = tables.emplace(texture.name, buildRowPrefixTable(device, renderer.shaders(), texture)).first;
      ref.table_seconds += it->second.build_seconds;
    }
    const VkDeviceAddress address = it->second.buffer.deviceAddress();
    const VkDeviceAddress columns = it->second.columns.deviceAddress();
    entries[i].table = {uint32_t(address), uint32_t(address >> 32), it->second.width, it->second.height};
    entries[i].columns = {uint32_t(columns), uint32_t(columns >> 32), 0u, 0u};
  }
  ref.row_tables = uint32_t(tables.size());

  const uint32_t bands = std::clamp(uint32_t(std::ceil(per_pass / std::max(options.samples_per_draw, 1.0))), 1u,
                                    max_axis * (tables.empty() ? 1u : rows_per_stratum));

  // The directory the shader reads the tables from.
  Buffer directory(device, std::max<size_t>(objects, 1) * sizeof(gpu::ReferenceObject),
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT, true,
                   "reference row-table directory");
  std::memcpy(directory.mapped(), entries.data(), entries.size() * sizeof(gpu::ReferenceObject));
  const VkDeviceAddress directory_address = directory.deviceAddress();
  // The plan's bits for the shader (none without a table: no pixel can take the rows then).
  std::optional<Buffer> mask_buffer;
  VkDeviceAddress mask_address = 0;
  if (!tables.empty()) {
    std::vector<uint32_t> words((pixels + 31) / 32, 0u);
    for (uint32_t p = 0; p < pixels; ++p)
      if (ref.row_plan[p]) words[gpu::rowMaskWord(p)] |= gpu::rowMaskBit(p);
    mask_buffer.emplace(device, words.size() * sizeof(uint32_t),
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT, true,
                        "reference row mask");
    std::memcpy(mask_buffer->mapped(), words.data(), words.size() * sizeof(uint32_t));
    mask_address = mask_buffer->deviceAddress();
  }

  gpu::ReferencePush push{};
  push.bands = bands;
  push.min_axis = ref.min_axis;
  push.max_axis = max_axis;
  push.density = density;
  push.rows_per_stratum = rows_per_stratum;
  push.flags = (options.rows_always ? REFERENCE_FLAG_ROWS_ALWAYS : 0u) |
               (options.no_rectangle ? REFERENCE_FLAG_NO_RECTANGLE : 0u);
  // The draw's pipelines (SceneRenderer::ShaderPass): the one without the rows for the pixels the
  // plan gives the area samples (none where it gives every covered pixel the rows), and the one with
  // them for the planned pixels, within their boxes (rowBoxes); each discards the other's pixels.
  std::vector<SceneRenderer::ShaderPass> passes;
  if (ref.row_pixels_planned < ref.covered_pixels || tables.empty())
    passes.push_back({kReferenceShader, PassConstants{}, std::nullopt});
  if (!tables.empty())
    for (const VkRect2D& box : rowBoxes(ref.row_plan, g.width, g.height)) {
      passes.push_back({kReferenceRowsShader, PassConstants{}, box});
      ref.row_box_pixels += uint64_t(box.extent.width) * box.extent.height;
      ++ref.row_boxes;
    }
  push.directory_lo = uint32_t(directory_address);
  push.directory_hi = uint32_t(directory_address >> 32);
  push.row_mask_lo = uint32_t(mask_address);
  push.row_mask_hi = uint32_t(mask_address >> 32);
  push.row_mask_width = g.width;

  std::vector<double> sum(pixels * 3, 0.0), first(pixels * 3, 0.0);
  std::vector<double> count(pixels, 0.0), first_count(pixels, 0.0);
  std::vector<float> background;
  ProgressBar bar(options.progress, options.label.empty() ? "reference" : options.label,
                  uint64_t(REFERENCE_PASSES) * bands);
  for (uint32_t pass = 0; pass < REFERENCE_PASSES; ++pass)
    for (uint32_t band = 0; band < bands; ++band) {
      throwIfStopRequested();  // a draw per band: SIGINT/SIGTERM under watch/view ends it here
      push.pass_index = pass;
      push.band = band;
      RenderedImage img = renderer.renderShader(passes, PassPush(push));
      for (size_t p = 0; p < pixels; ++p) {
        if (!mask[p]) continue;
        const float* c = &img.rgba[p * 4];
        double n = c[3];
        for (int k = 0; k < 3; ++k) sum[p * 3 + k] += double(c[k]) * n;
        count[p] += n;
        if (pass == 0) {
          for (int k = 0; k < 3; ++k) first[p * 3 + k] += double(c[k]) * n;
          first_count[p] += n;
        }
      }
      if (background.empty()) background = std::move(img.rgba);
      ++ref.draws;
      bar.update(ref.draws);
    }
  ref.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  ref.rgba = background;  // uncovered pixels keep the clear colour
  ref.first_pass = background;
  ref.min_samples = ref.covered_pixels ? std::numeric_limits<double>::infinity() : 0.0;
  for (size_t p = 0; p < pixels; ++p) {
    if (!mask[p]) continue;
    for (int k = 0; k < 3; ++k) {
      ref.rgba[p * 4 + k] = count[p] > 0 ? float(sum[p * 3 + k] / count[p]) : 0.0f;
      ref.first_pass[p * 4 + k] = first_count[p] > 0 ? float(first[p * 3 + k] / first_count[p]) : 0.0f;
    }
    ref.rgba[p * 4 + 3] = 1.0f;
    ref.first_pass[p * 4 + 3] = 1.0f;
    ref.total_samples += uint64_t(count[p]);
    ref.mean_samples += first_count[p];
    ref.max_samples = std::max(ref.max_samples, first_count[p]);
    ref.min_samples = std::min(ref.min_samples, first_count[p]);
  }
  if (ref.covered_pixels) ref.mean_samples /= double(ref.covered_pixels);
  ref.non_finite = compareImages(ref.rgba, ref.rgba, &mask).non_finite;
  ref.k_vs_4k = compareImages(ref.first_pass, ref.rgba, &mask);
  return ref;
}

}  // namespace tf
