// The bench command: runs each scene, prints a line per mode and the summary, writes report.json,
// error_vs_time.png, the error pictures, report.md and report.html (and the images with --images).
#include "cli/bench_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/command_context.h"
#include "cli/number_checks.h"
#include "cli/scene_names.h"
#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "core/nearest_name.h"
#include "core/number_text.h"
#include "core/progress_bar.h"
#include "core/temporary_files.h"
#include "core/terminal_text.h"
#include "eval/bench_html.h"
#include "eval/bench_report.h"
#include "eval/bench_summary.h"
#include "eval/filter_bench.h"
#include "eval/image_writer.h"
#include "eval/oiio_peer.h"
#include "render/device_fit.h"
#include "scene/filter_registry.h"
#include "scene/scene_parser.h"

namespace tf {

namespace {

struct BenchArgs {
  std::vector<std::string> scenes;
  std::string output_dir = "out/bench";
  int runs = 5;
  bool no_peer = false;
  int peer_threads = 2;
  uint32_t reference_samples = 0;   // 0: the scene's
  float reference_density = 0;      // 0: the scene's
  uint32_t reference_max_axis = 0;  // 0: the scene's
  bool reference_area_only = false;
  bool reference_rows_always = false;
  bool reference_rows_at_any_scale = false;
  bool images = false;
  double error_budget = kDefaultErrorBudget;
  std::string truth_device;  // "": the bench's device if it can draw the truth, else the first that can
  std::string focus;         // --focus: the mode the crops, the focus picture and the summary follow
  std::string baseline;      // --baseline: what the focus is compared with ("": each scene's default)
  SceneOverrides overrides;
};

// --focus and --baseline name a mode some scene lists (did you mean, otherwise).
void checkFocusModes(const BenchArgs& args, const std::vector<SceneDesc>& scenes) {
  std::vector<std::string> listed;
  for (const auto& scene : scenes)
    for (const auto& mode : scene.filters)
      if (std::find(listed.begin(), listed.end(), mode.name) == listed.end()) listed.push_back(mode.name);
  if (!args.no_peer)
    for (const char* peer : {"oiio-trilinear", "oiio-aniso-16"}) listed.push_back(peer);
  std::string all;
  for (const auto& name : listed) all += (all.empty() ? "" : ", ") + name;
  if (!args.baseline.empty() && args.focus.empty()) throw InputError("--baseline: only with --focus MODE");
  for (const auto& [option, mode] : {std::pair<const char*, std::string>{"--focus", args.focus},
                                     std::pair<const char*, std::string>{"--baseline", args.baseline}})
    if (!mode.empty() && std::find(listed.begin(), listed.end(), mode) == listed.end())
      throw InputError(std::string(option) + ": " + mode + ": no scene lists it" + didYouMean(mode, listed) +
                       "; the scenes' modes: " + all);
}

// The ground truth's pixel integrals need shaderFloat64, shaderInt64 and bufferDeviceAddress
// (DeviceCapabilities::fp64Tables). Returns the device to draw it on when that is not the
// bench's own (null when it is), with its shader library.
struct TruthDevice {
  std::unique_ptr<Device> device;
  std::unique_ptr<ShaderLibrary> shaders;
};
TruthDevice truthDeviceFor(const BenchArgs& args, const GlobalOptions& global, const Device& bench_device) {
  TruthDevice truth;
  DeviceOptions options = global.deviceOptions();
  if (!args.truth_device.empty()) {
    options.device_selector = args.truth_device;
  } else if (bench_device.capabilities().fp64Tables()) {
    return truth;
  } else if (auto index = Device::firstWithFp64Tables()) {
    options.device_selector = std::to_string(*index);
  } else {
    throw DeviceError(bench_device.name() + " lacks " + bench_device.capabilities().fp64TablesLack() +
                      ", which the ground truth needs, and no other device here has them ('texfilter devices'; "
                      "lavapipe, in Debian's mesa-vulkan-drivers, has them)");
  }
  truth.device = std::make_unique<Device>(options);
  if (!truth.device->capabilities().fp64Tables())
    throw DeviceError("--truth-device: " + truth.device->name() + " lacks " +
                      truth.device->capabilities().fp64TablesLack() + ", which the ground truth needs");
  truth.shaders = std::make_unique<ShaderLibrary>(shaderDirOf(global));
  std::cerr << "texfilter: bench: the ground truth is drawn on " << truth.device->name() << ", the modes on "
            << bench_device.name() << "\n";
  return truth;
}

// Removes a folder (with what is in it) when the command ends, however it ends; nothing for an empty path.
struct RemoveOnExit {
  std::filesystem::path path;
  ~RemoveOnExit() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

// The table's name columns, as wide as the longest name in them (as compare's and check's tables).
struct Columns {
  int scene = 5, mode = 4;  // "scene", "mode"
};

Columns columnsFor(const std::vector<SceneDesc>& scenes, bool peer) {
  Columns w;
  for (const auto& scene : scenes) {
    w.scene = std::max(w.scene, int(scene.name.size()));
    for (const auto& mode : scene.filters) w.mode = std::max(w.mode, int(mode.name.size()));
  }
  if (peer)
    for (const auto& peer_mode : kOiioPeerModes) w.mode = std::max(w.mode, int(std::string(peer_mode.name).size()));
  return w;
}

std::string header(const Columns& w) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %-8s %10s %17s %10s %9s %7s %8s %7s %7s  %s", w.scene, "scene", w.mode,
                "mode", "kind", "time ms", "runs min-max", "wall ms", "rmse", "psnr", "max", "NaN/Inf", "outside",
                "result");
  return line;
}

std::string row(const Columns& w, const SceneBench& s, const ModeResult& r) {
  char line[1024];
  char range[64];
  std::snprintf(range, sizeof(range), "%.3f-%.3f", r.timeRange().first, r.timeRange().second);
  std::snprintf(line, sizeof(line), "%-*s %-*s %-8s %10.3f %17s %10.3f %9.5f %7.2f %8.4f %7llu %7llu  %s", w.scene,
                s.scene.c_str(), w.mode, r.name.c_str(), modeFamilyName(r.family), r.time_ms(), range, r.wall_ms,
                r.metrics.rmse, r.metrics.psnr, r.metrics.max_abs,
                static_cast<unsigned long long>(r.metrics.non_finite),
                static_cast<unsigned long long>(r.metrics.out_of_range), r.pass ? "pass" : "FAIL");
  return line;
}

int run(const BenchArgs& args, const GlobalOptions& global) {
  if (args.runs < 1) throw InputError("--runs: expected at least 1");
  if (!(args.error_budget > 0)) throw InputError("--error-budget: expected an RMSE above 0");
  // Images are DIR/<scene name>-<mode>: one set per scene.
  std::vector<SceneDesc> scenes = loadScenesForOutput(args.scenes, args.overrides);
  checkFocusModes(args, scenes);
  const std::filesystem::path dir(args.output_dir);
  ensureWritableDirectory(dir);
  if (args.images) ensureWritableDirectory(dir / "images");
  // The linear images the error pictures are drawn from: kept in DIR/images with --images, else
  // in a hidden folder removed once the pictures are drawn.
  const std::filesystem::path exr_dir = args.images ? dir / "images" : dir / (".exr-" + std::to_string(::getpid()));
  ensureWritableDirectory(exr_dir);
  const RemoveOnExit remove_exr_dir{args.images ? std::filesystem::path() : exr_dir};
  std::optional<TemporaryFileRegistration> exr_dir_on_signal;  // SIGINT/SIGTERM remove it too
  if (!args.images) exr_dir_on_signal.emplace(exr_dir, /*flat_folder=*/true);
  ensureWritableDirectory(dir / "pictures");
  // A previous run's pictures of these scenes must not stand in for this run's if drawing fails.
  for (const auto& scene : scenes)
    for (const char* suffix : {"-error.png", "-signed.png", "-crops.png", "-focus.png", "-pictures.json"}) {
      std::error_code ec;
      std::filesystem::remove(dir / "pictures" / (scene.name + suffix), ec);
    }
  CommandContext context(global);
  for (auto& scene : scenes) dropModesDeviceLacks(scene, context.device());

  BenchOptions options;
  options.runs = args.runs;
  options.cpu_peer = !args.no_peer;
  options.peer_threads = std::max(args.peer_threads, 1);
  if (args.reference_samples) options.reference_samples = args.reference_samples;
  if (args.reference_density > 0) options.reference_density = args.reference_density;
  if (args.reference_max_axis) options.reference_max_axis = args.reference_max_axis;
  options.reference_area_only = args.reference_area_only;
  options.reference_rows_always = args.reference_rows_always;
  options.reference_rows_at_any_scale = args.reference_rows_at_any_scale;
  const TruthDevice truth = truthDeviceFor(args, global, context.device());
  options.truth_device = truth.device.get();
  options.truth_shaders = truth.shaders.get();
  options.work_dir = dir;
  options.progress = progressStreamOrNull();
  if (global.verbose) options.log = &std::cerr;

  std::vector<SceneBench> results;
  bool all_pass = true;
  const Columns columns = columnsFor(scenes, !args.no_peer);
  std::cout << header(columns) << "\n";
  for (const auto& scene : scenes) {
    options.on_image = [&](const std::string& name, uint32_t w, uint32_t h, const std::vector<float>& rgba) {
      const std::string base = (exr_dir / (scene.name + "-" + name)).string();
      writeExrLinear(base + ".exr", w, h, rgba);
      if (args.images) writePngSrgb(base + ".png", w, h, rgba);
    };
    SceneBench s = benchScene(context.device(), context.shaders(), scene, options);
    for (const auto& r : s.modes) std::cout << row(columns, s, r) << "\n";
    for (const auto& [a, b] : uncertainOrderings(s))
      std::cout << s.scene << ": warning: " << a->name << " and " << b->name
                << " are not ordered by this run: their runs overlap (" << formatNumber("%.3f", a->timeRange().first)
                << "-" << formatNumber("%.3f", a->timeRange().second) << " and "
                << formatNumber("%.3f", b->timeRange().first) << "-" << formatNumber("%.3f", b->timeRange().second)
                << " ms; more --runs may settle it)\n";
    std::printf("%-*s reference: K >= %u (mean %.0f, max %.0f), K vs 4K RMSE %.6f, best RMSE %.5f: %s\n", columns.scene,
                terminalText(s.scene).c_str(), s.reference.min_axis * s.reference.min_axis, s.reference.mean_samples,
                s.reference.max_samples, s.reference.k_vs_4k.rmse, s.best_rmse,
                s.converged ? "converged" : "NOT converged");
    std::fflush(stdout);
    if (!s.pass) {
      all_pass = false;
      std::cerr << "texfilter: " << s.scene << ": a mode is outside its bound or has NaN/Inf pixels (see the report)\n";
    }
    if (!s.converged) {
      // Where the pixels that need the most strata already have the cap, only the cap helps.
      const double cap = options.reference_max_axis.value_or(scene.bench.reference_max_axis);
      const bool capped = s.reference.max_samples >= cap * cap;
      std::cerr << "texfilter: warning: " << s.scene << ": the reference's K and 4K estimates differ by "
                << s.reference.k_vs_4k.rmse << " RMSE, not far less than the best mode's " << s.best_rmse
                << ": errors below that are not resolved ("
                << (capped ? "its pixels reach bench.reference_max_axis = " + std::to_string(int(cap)) +
                                 " strata per axis: raise it (--reference-max-axis)"
                           : std::string("raise bench.reference_samples / reference_density"))
                << ")\n";
    }
    results.push_back(std::move(s));
  }
  BenchRunInfo info;
  info.run = collectRunInfo(&context.device());
  info.runs = args.runs;
  info.peer_threads = options.peer_threads;
  info.error_budget = args.error_budget;
  if (args.images) info.images_dir = "images";
  info.focus = args.focus;
  info.baseline = args.baseline;
  std::cout << benchSummaryText(summarizeBench(results, args.error_budget, args.focus, args.baseline));
  // The scripts read report.json; it is written again below with the pictures they made.
  writeTextAtomically(dir / "report.json", benchJson(results, info).dump(2) + "\n");
  std::string plot_skipped = plotErrorVsTime(dir / "report.json", dir / "error_vs_time.png");
  if (plot_skipped.empty()) info.plot = "error_vs_time.png";
  std::string maps_skipped = plotErrorMaps(dir / "report.json", exr_dir, dir / "pictures");
  for (const auto& s : results)
    if (auto pictures = readScenePictures(dir, "pictures", s.scene)) info.pictures[s.scene] = *pictures;
  writeTextAtomically(dir / "report.json", benchJson(results, info).dump(2) + "\n");
  writeTextAtomically(dir / "report.md", benchMarkdown(results, info));
  writeTextAtomically(dir / "report.html", benchHtml(results, info));
  std::cout << "wrote " << (dir / "report.html").string() << " (open it in a browser), " << (dir / "report.md").string()
            << ", " << (dir / "report.json").string();
  if (plot_skipped.empty()) std::cout << ", " << (dir / "error_vs_time.png").string();
  if (maps_skipped.empty()) std::cout << ", " << (dir / "pictures").string() << "/";
  std::cout << "\n";
  if (!plot_skipped.empty()) std::cout << "plot skipped: " << plot_skipped << "\n";
  if (!maps_skipped.empty()) std::cout << "error pictures skipped: " << maps_skipped << "\n";
  context.checkValidationClean();
  if (truth.device) checkValidationClean(*truth.device);
  return all_pass ? kExitOk : kExitToleranceFailed;
}

}  // namespace

std::function<int()> addBenchCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Score every filter mode a scene lists, and OpenImageIO's TextureSystem (trilinear, anisotropic 16) as a CPU "
      "peer, against a supersampled ground truth (RMSE, PSNR, max error, NaN/Inf pixels in linear light), next to "
      "each mode's time (GPU timestamps and submit-to-fence wall clock, median of the runs after a warm-up) and the "
      "memory it needs beyond the base texture. Writes DIR/report.html (tables, plot, per scene each mode's error "
      "picture against the truth and crops where the modes differ most, in DIR/pictures), DIR/report.md, "
      "DIR/report.json and DIR/error_vs_time.png, and prints the fastest mode within --error-budget per scene. "
      "Exit 1 when a mode is outside the bound its scene states (bench.max_rmse) or has NaN/Inf pixels; a reference "
      "that did not converge is flagged in the report and warned about");
  addSceneFilesArgument(*cmd, args->scenes);
  cmd->add_option("-o,--output", args->output_dir, "Folder for the reports")->capture_default_str();
  cmd->add_option("--runs", args->runs, "Timed runs per mode after one warm-up (the median is reported)")
      ->capture_default_str();
  cmd->add_flag("--no-peer", args->no_peer, "Leave the OpenImageIO CPU peer out");
  cmd->add_option("--peer-threads", args->peer_threads, "Threads of the CPU peer")->capture_default_str();
  cmd->add_option("--reference-samples", args->reference_samples,
                  "K: samples per pixel at least for the ground truth (default: the scene's bench.reference_samples, "
                  "else 256); the 4K estimate has four times as many")
      ->check(CLI::Range(1u, 65025u));
  cmd->add_option("--reference-density", args->reference_density,
                  "Ground-truth strata per texel along each edge of a pixel's pre-image (default: the scene's "
                  "bench.reference_density, else 1)")
      ->check(finiteRange(0.0625, 64.0));
  cmd->add_option("--reference-max-axis", args->reference_max_axis,
                  "Ground-truth strata per axis of a pixel at most (default: the scene's bench.reference_max_axis, "
                  "else 256; caps extreme minification)")
      ->check(CLI::Range(1u, 4095u));
  cmd->add_flag("--reference-area-only", args->reference_area_only,
                "Ground truth by stratified samples of each pixel's area only, as before the exact row integrals "
                "(for comparison; slower to converge)");
  cmd->add_flag("--reference-rows-always", args->reference_rows_always,
                "Ground truth by exact row integrals wherever they apply, without the per-pixel choice between rows "
                "and area samples (to measure what a row costs: tools/reference_row_cost.py)")
      ->excludes("--reference-area-only");
  cmd->add_flag("--reference-rows-at-any-scale", args->reference_rows_at_any_scale,
                "Ground truth by exact row integrals for the pixels they suit even where those are a few (at most 1% "
                "of the covered pixels) whose area samples cost less than the rows' table and pipeline (by default "
                "those take the area samples)")
      ->excludes("--reference-area-only");
  cmd->add_option("--truth-device", args->truth_device,
                  "Vulkan device the ground truth is drawn on, an index or part of its name (default: the bench's "
                  "--device when it has shaderFloat64 and shaderInt64, else the first device that has them)");
  cmd->add_flag("--images", args->images,
                "Also write every image to DIR/images: each mode's and the reference's as PNG (sRGB) and EXR (linear), "
                "and the coverage mask");
  cmd->add_option("--focus", args->focus,
                  "Follow one mode (your own, say): the crops are where it differs most from the other modes, "
                  "pictures/SCENE-focus.png maps where its error is below or above the baseline's, and the summary "
                  "says per scene where it wins and loses");
  cmd->add_option("--baseline", args->baseline,
                  "What --focus is compared with (default: hw-trilinear, else the scene's fastest hardware mode)");
  cmd->add_option("--error-budget", args->error_budget,
                  "RMSE (linear light) a mode may have to count as good enough: the summary names the fastest mode "
                  "within it per scene")
      ->capture_default_str()
      ->check(finitePositive());
  addOverrideOptions(*cmd, args->overrides);
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
