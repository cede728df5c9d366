// The benchmark of one scene: G-buffer, ground truth, every mode timed and scored, the CPU peer.
#include "eval/filter_bench.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <ostream>
#include <set>

#include "core/errors.h"
#include "core/number_text.h"
#include "core/statistics.h"
#include "eval/gbuffer_pass.h"
#include "eval/oiio_peer.h"
#include "filters/footprint.h"
#include "render/scene_renderer.h"
#include "scene/filter_registry.h"
#include "texture/mip_chain.h"
#include "vk/device.h"

namespace tf {

namespace {

std::optional<double> boundFor(const BenchDesc& bench, const std::string& mode) {
  auto it = bench.max_rmse_by_mode.find(mode);
  if (it != bench.max_rmse_by_mode.end()) return it->second;
  return bench.max_rmse;
}

// Memory beyond level 0 that the renderer built, per kind, over the scene's textures.
struct BuiltMemory {
  uint64_t base = 0;
  uint64_t mip_chain = 0;
  uint64_t sat = 0;
};

BuiltMemory builtMemory(const SceneRenderer& renderer) {
  BuiltMemory memory;
  std::set<std::string> seen;
  for (size_t i = 0; i < renderer.scene().objects.size(); ++i) {
    const GpuTexture& texture = renderer.objectTexture(i);
    if (seen.insert(texture.name).second) memory.base += mipChainMemory(texture.extent, 1, texture.format).level0_bytes;
  }
  for (const auto& record : renderer.buildRecords()) {
    if (record.kind == BuildKind::MipChain) memory.mip_chain += record.bytes;
    if (record.kind == BuildKind::SummedAreaTable) memory.sat += record.bytes;
  }
  return memory;
}

void footprintStats(const GBuffer& g, SceneBench& result) {
  for (uint32_t y = 0; y < g.height; ++y)
    for (uint32_t x = 0; x < g.width; ++x) {
      if (g.object(x, y) < 0) continue;
      CpuFootprint f{glm::dvec3(g.at(g.coord, x, y)), glm::dvec3(g.at(g.dx, x, y)), glm::dvec3(g.at(g.dy, x, y))};
      Ellipse e = footprintEllipse(f);
      if (!std::isfinite(e.major) || !std::isfinite(e.minor) || !(e.minor > 0)) {
        ++result.degenerate_footprints;
        continue;
      }
      result.max_major_texels = std::max(result.max_major_texels, e.major);
      result.max_anisotropy = std::max(result.max_anisotropy, e.major / e.minor);
    }
}

void logLine(const BenchOptions& options, const std::string& line) {
  if (options.log) *options.log << line << "\n" << std::flush;
}

void finishMode(ModeResult& r, const std::optional<double>& bound) {
  r.gpu_ms = median(r.gpu_ms_runs);
  r.wall_ms = median(r.wall_ms_runs);
  r.bound = bound;
  r.pass = r.metrics.non_finite == 0 && (!bound || r.metrics.rmse <= *bound);
}

// The result's description of the scene; the numbers come from the stages.
SceneBench sceneHeader(const Device& device, const SceneDesc& scene) {
  SceneBench result;
  result.scene = scene.name;
  result.file = scene.file.string();
  result.description = scene.description;
  result.width = scene.width;
  result.height = scene.height;
  result.device = device.name();
  return result;
}

// The scene's modes, and hw-trilinear when the CPU peer runs: the peer reads the device's mip
// chain, so one must be built.
std::vector<FilterMode> modesToBuild(const std::vector<FilterMode>& modes, bool peer) {
  std::vector<FilterMode> built = modes;
  if (peer) built.push_back(*parseFilterMode("hw-trilinear"));
  return built;
}

// The ground truth over the G-buffer, with the options the command or the scene gives.
ReferenceImage referenceStage(SceneRenderer& renderer, const GBuffer& g, const std::vector<bool>& mask,
                              const SceneDesc& scene, const BenchOptions& options) {
  ReferenceOptions ref_options;
  ref_options.min_samples = options.reference_samples.value_or(scene.bench.reference_samples);
  ref_options.density = options.reference_density.value_or(scene.bench.reference_density);
  ref_options.max_axis = options.reference_max_axis.value_or(scene.bench.reference_max_axis);
  ref_options.area_only = options.reference_area_only;
  ref_options.rows_always = options.reference_rows_always;
  ref_options.rows_at_any_scale = options.reference_rows_at_any_scale;
  ref_options.progress = options.progress;
  ref_options.label = scene.name + ": reference";
  ReferenceImage ref = renderReference(renderer, g, ref_options);
  logLine(options, scene.name + ": reference " + std::to_string(ref.draws) + " draws, " +
                       std::to_string(ref.total_samples) + " samples in " + std::to_string(ref.seconds) + " s");
  if (ref.row_pixels_below_fixed_costs > 0)
    logLine(options,
            scene.name + ": reference by area samples only: the " + std::to_string(ref.row_pixels_below_fixed_costs) +
                " pixels the rows would take replace " + formatNumber("%.3g", ref.row_replaced_area_samples) +
                " area samples, less than the rows' fixed costs (" + formatNumber("%.3g", ref.row_fixed_costs) +
                ": table build and pipeline; --reference-rows-at-any-scale takes them anyway)");
  if (options.on_image) {
    options.on_image("reference", ref.width, ref.height, ref.rgba);
    options.on_image("reference-K", ref.width, ref.height, ref.first_pass);
    // The pixels the errors are taken over (1 where an object covers the pixel), for pictures of them.
    std::vector<float> coverage(mask.size() * 4, 1.0f);
    for (size_t p = 0; p < mask.size(); ++p)
      for (int c = 0; c < 3; ++c) coverage[p * 4 + c] = mask[p] ? 1.0f : 0.0f;
    options.on_image("coverage", g.width, g.height, coverage);
  }
  return ref;
}

// Warm-up and scoring: one render of every mode (pipelines, caches; renders are deterministic,
// so this image is the one every run makes).
std::vector<ModeResult> scoreModes(SceneRenderer& renderer, const std::vector<FilterMode>& modes,
                                   const ReferenceImage& ref, const std::vector<bool>& mask, const BuiltMemory& memory,
                                   const BenchOptions& options) {
  std::vector<ModeResult> results;
  for (const auto& mode : modes) {
    ModeResult r;
    r.name = mode.name;
    r.family = modeFamilyOf(mode.family());
    RenderedImage image = renderer.render(mode);
    r.metrics = compareImages(image.rgba, ref.rgba, &mask);
    if (mode.needsMipChain()) {
      r.extra_bytes += memory.mip_chain;
      r.extra_what = "mip chain";
    }
    if (mode.needsSat()) {
      r.extra_bytes += memory.sat;
      r.extra_what = r.extra_what.empty() ? "summed-area table" : r.extra_what + " + summed-area table";
    }
    if (options.on_image) options.on_image(r.name, image.width, image.height, image.rgba);
    results.push_back(std::move(r));
  }
  return results;
}

// The CPU peer's modes scored the same way, appended after the device's.
void appendPeerScores(OiioPeer& oiio, const GBuffer& g, const SceneDesc& scene, const ReferenceImage& ref,
                      const std::vector<bool>& mask, const BuiltMemory& memory, const BenchOptions& options,
                      std::vector<ModeResult>& results) {
  for (const auto& peer_mode : kOiioPeerModes) {
    ModeResult r;
    r.name = peer_mode.name;
    r.family = ModeFamily::Cpu;
    std::vector<float> image = oiio.filter(g, peer_mode.mode, options.peer_threads, scene.background, nullptr);
    r.metrics = compareImages(image, ref.rgba, &mask);
    r.extra_bytes = memory.mip_chain;
    r.extra_what = "mip chain";
    if (options.on_image) options.on_image(r.name, g.width, g.height, image);
    results.push_back(std::move(r));
  }
}

// Timed runs, round-robin over the modes so that a change in the machine's load (other work on
// the CPU cores lavapipe runs on) falls on every mode alike rather than on whichever ran then.
// `results` holds the device modes in `modes` order, then the peer's (when `oiio`).
void timeModes(SceneRenderer& renderer, const std::vector<FilterMode>& modes, OiioPeer* oiio, const GBuffer& g,
               const SceneDesc& scene, const BenchOptions& options, std::vector<ModeResult>& results) {
  const int runs = std::max(options.runs, 1);
  for (int run = 0; run < runs; ++run) {
    for (size_t m = 0; m < modes.size(); ++m) {
      RenderedImage image = renderer.render(modes[m]);
      results[m].gpu_ms_runs.push_back(image.gpu_ms);
      results[m].wall_ms_runs.push_back(image.wall_ms);
    }
    if (oiio)
      for (size_t k = 0; k < std::size(kOiioPeerModes); ++k) {
        double ms = 0;
        oiio->filter(g, kOiioPeerModes[k].mode, options.peer_threads, scene.background, &ms);
        results[modes.size() + k].wall_ms_runs.push_back(ms);
      }
  }
}

// Medians, bounds and memory ratios per mode, the modes sorted by time, the scene's verdict and
// convergence; the reference's images are dropped (their numbers stay).
void finishScene(const SceneDesc& scene, const std::vector<bool>& mask, const BuiltMemory& memory,
                 const BenchOptions& options, SceneBench& result) {
  for (auto& r : result.modes) {
    finishMode(r, boundFor(scene.bench, r.name));
    logLine(options, scene.name + ": " + r.name + " rmse " + std::to_string(r.metrics.rmse) + ", " +
                         std::to_string(r.time_ms()) + " ms");
  }

  for (auto& r : result.modes) r.extra_ratio = memory.base ? double(r.extra_bytes) / double(memory.base) : 0.0;
  std::stable_sort(result.modes.begin(), result.modes.end(),
                   [](const ModeResult& a, const ModeResult& b) { return a.time_ms() < b.time_ms(); });
  result.best_rmse = std::numeric_limits<double>::infinity();
  bool all_pass = true;
  for (const auto& r : result.modes) {
    if (r.metrics.non_finite == 0) result.best_rmse = std::min(result.best_rmse, r.metrics.rmse);
    all_pass = all_pass && r.pass;
  }
  if (!std::isfinite(result.best_rmse)) result.best_rmse = 0;
  const ReferenceImage& ref = result.reference;
  double sum_sq = 0;
  for (size_t p = 0; p < mask.size(); ++p)
    if (mask[p])
      for (int c = 0; c < 3; ++c) sum_sq += double(ref.rgba[p * 4 + c]) * ref.rgba[p * 4 + c];
  result.reference_rms = ref.covered_pixels ? std::sqrt(sum_sq / (3.0 * double(ref.covered_pixels))) : 0.0;
  result.converged =
      ref.k_vs_4k.rmse <= std::max(kConvergenceFraction * result.best_rmse, kConvergenceFloor * result.reference_rms);
  result.pass = all_pass && ref.non_finite == 0;
  result.reference.rgba.clear();
  result.reference.rgba.shrink_to_fit();
  result.reference.first_pass.clear();
  result.reference.first_pass.shrink_to_fit();
}

}  // namespace

const char* modeFamilyName(ModeFamily family) {
  switch (family) {
    case ModeFamily::Hardware: return "hardware";
    case ModeFamily::Custom: return "custom";
    case ModeFamily::Cpu: return "cpu";
  }
  return "custom";
}

ModeFamily modeFamilyOf(FilterFamily family) {
  return family == FilterFamily::Hardware ? ModeFamily::Hardware : ModeFamily::Custom;
}

SceneBench benchScene(const Device& device, ShaderLibrary& shaders, SceneDesc scene, const BenchOptions& options) {
  scene.shading.model = ShadingModel::Unlit;
  const std::vector<FilterMode>& modes = scene.filters;
  std::optional<std::string> peer_unsupported = oiioPeerUnsupported(scene);
  const bool peer = options.cpu_peer && !peer_unsupported;

  SceneBench result = sceneHeader(device, scene);
  SceneRenderer renderer(device, shaders, scene, modesToBuild(modes, peer));
  const BuiltMemory memory = builtMemory(renderer);
  result.base_bytes = memory.base;
  GBuffer g = renderGBuffer(renderer);
  footprintStats(g, result);

  std::vector<bool> mask;
  if (options.truth_device && options.truth_device != &device) {
    // The scene again on the truth's device (its textures only: the truth reads level 0), drawn
    // there; the modes below are scored over its coverage.
    SceneRenderer truth_renderer(*options.truth_device, *options.truth_shaders, scene, {});
    GBuffer truth_g = renderGBuffer(truth_renderer);
    mask = coverageMask(truth_g);
    result.reference = referenceStage(truth_renderer, truth_g, mask, scene, options);
    result.truth_device = options.truth_device->name();
  } else {
    mask = coverageMask(g);
    result.reference = referenceStage(renderer, g, mask, scene, options);
  }
  const ReferenceImage& ref = result.reference;

  std::unique_ptr<OiioPeer> oiio;
  if (peer) {
    oiio = std::make_unique<OiioPeer>(device, renderer, options.work_dir);
    result.peer_note = oiio->describe() + "; " + std::to_string(options.peer_threads) +
                       " threads; only the lookups are timed (the G-buffer is their input)";
  } else {
    result.peer_note = options.cpu_peer ? "CPU peer left out: " + *peer_unsupported : "CPU peer left out (--no-peer)";
  }
  result.modes = scoreModes(renderer, modes, ref, mask, memory, options);
  if (oiio) appendPeerScores(*oiio, g, scene, ref, mask, memory, options, result.modes);
  timeModes(renderer, modes, oiio.get(), g, scene, options, result.modes);
  finishScene(scene, mask, memory, options, result);
  return result;
}

std::pair<double, double> ModeResult::timeRange() const {
  const std::vector<double>& runs = family == ModeFamily::Cpu || gpu_ms_runs.empty() ? wall_ms_runs : gpu_ms_runs;
  if (runs.empty()) return {time_ms(), time_ms()};
  const auto [lo, hi] = std::minmax_element(runs.begin(), runs.end());
  return {*lo, *hi};
}

std::vector<std::pair<const ModeResult*, const ModeResult*>> uncertainOrderings(const SceneBench& scene) {
  std::vector<const ModeResult*> order;
  for (const auto& mode : scene.modes) order.push_back(&mode);
  std::stable_sort(order.begin(), order.end(),
                   [](const ModeResult* a, const ModeResult* b) { return a->time_ms() < b->time_ms(); });
  std::vector<std::pair<const ModeResult*, const ModeResult*>> uncertain;
  for (size_t i = 1; i < order.size(); ++i)
    if (order[i]->timeRange().first <= order[i - 1]->timeRange().second) uncertain.emplace_back(order[i - 1], order[i]);
  return uncertain;
}

}  // namespace tf
