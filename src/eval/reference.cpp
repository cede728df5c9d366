// Ground-truth rendering: plans the draws from the G-buffer footprints, runs the four nested
// passes band by band, and sums them in double on the host.
#include "eval/reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/errors.h"
#include "core/progress_bar.h"
#include "core/stop_request.h"
#include "reference_types.h"

namespace tf {

namespace {

constexpr const char* kReferenceShader = "eval/reference.frag";

// The shader's strata per axis (reference_types.h) for the G-buffer's footprint edge.
double strataAlong(glm::vec3 edge, uint32_t lo, uint32_t hi, double density) {
  return gpu::strataAlong(float(glm::length(glm::dvec3(edge))), int(lo), int(hi), float(density));
}

}  // namespace

std::vector<bool> coverageMask(const GBuffer& gbuffer) {
  std::vector<bool> mask(size_t(gbuffer.width) * gbuffer.height);
  for (uint32_t y = 0; y < gbuffer.height; ++y)
    for (uint32_t x = 0; x < gbuffer.width; ++x) mask[size_t(y) * gbuffer.width + x] = gbuffer.object(x, y) >= 0;
  return mask;
}

ReferenceImage renderReference(SceneRenderer& renderer, const GBuffer& g, const ReferenceOptions& options) {
  ReferenceImage ref;
  ref.width = g.width;
  ref.height = g.height;
  const size_t pixels = size_t(g.width) * g.height;
  const std::vector<bool> mask = coverageMask(g);

  ref.min_axis =
      std::clamp(uint32_t(std::ceil(std::sqrt(double(options.min_samples)))), 1u, uint32_t(REFERENCE_MAX_AXIS));
  const uint32_t max_axis = std::clamp(options.max_axis, ref.min_axis, uint32_t(REFERENCE_MAX_AXIS));
  // Strata per texel, at least 1/16 (a pre-image of 16 texels gets one stratum per axis).
  const float density = std::max(options.density, 1.0f / 16.0f);

  // Plan: the pass-0 samples of every covered pixel, from the G-buffer's footprints.
  double per_pass = 0;
  for (uint32_t y = 0; y < g.height; ++y)
    for (uint32_t x = 0; x < g.width; ++x) {
      if (g.object(x, y) < 0) continue;
      ++ref.covered_pixels;
      double nx = strataAlong(g.at(g.dx, x, y), ref.min_axis, max_axis, density);
      double ny = strataAlong(g.at(g.dy, x, y), ref.min_axis, max_axis, density);
      per_pass += nx * ny;
    }
  const uint32_t bands =
      std::clamp(uint32_t(std::ceil(per_pass / std::max(options.samples_per_draw, 1.0))), 1u, max_axis);
  gpu::ReferencePush push{};
  push.bands = bands;
  push.min_axis = ref.min_axis;
  push.max_axis = max_axis;
  push.density = density;

  std::vector<double> sum(pixels * 3, 0.0), first(pixels * 3, 0.0);
  std::vector<double> count(pixels, 0.0), first_count(pixels, 0.0);
  std::vector<float> background;
  ProgressBar bar(options.progress, options.label.empty() ? "reference" : options.label,
                  uint64_t(REFERENCE_PASSES) * bands);
  auto start = std::chrono::steady_clock::now();
  for (uint32_t pass = 0; pass < REFERENCE_PASSES; ++pass)
    for (uint32_t band = 0; band < bands; ++band) {
      throwIfStopRequested();  // a draw per band: SIGINT/SIGTERM under watch/view ends it here
      push.pass_index = pass;
      push.band = band;
      RenderedImage img = renderer.renderShader(kReferenceShader, PassConstants{}, PassPush(push));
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
  }
  if (ref.covered_pixels) ref.mean_samples /= double(ref.covered_pixels);
  ref.non_finite = compareImages(ref.rgba, ref.rgba, &mask).non_finite;
  ref.k_vs_4k = compareImages(ref.first_pass, ref.rgba, &mask);
  return ref;
}

}  // namespace tf
