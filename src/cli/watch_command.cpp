// The watch command.
#include "cli/watch_command.h"

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "cli/command_context.h"
#include "cli/number_checks.h"
#include "cli/scene_overrides.h"
#include "cli/stop_signal.h"
#include "core/errors.h"
#include "core/output_error.h"
#include "eval/image_writer.h"
#include "reload/reload_controller.h"
#include "render/device_fit.h"
#include "scene/scene_parser.h"

namespace tf {

namespace {

struct WatchArgs {
  std::string scene;
  std::string output_dir = "out";
  SceneOverrides overrides;
  bool rebuild_mips = false;
  uint64_t max_reloads = 0;  // 0: no limit
  double timeout_s = 0;      // 0: no limit
};

// Renders every mode of the current scene into DIR/<scene>-<mode>.png; returns the count.
size_t renderAll(ReloadController& controller, const std::string& output_dir) {
  const SceneDesc& scene = controller.scene();
  size_t count = 0;
  for (const auto& mode : scene.filters) {
    RenderedImage image = controller.renderer().render(mode);
    writePngSrgb(std::filesystem::path(output_dir) / (scene.name + "-" + mode.name + ".png"), image.width, image.height,
                 image.rgba);
    ++count;
  }
  return count;
}

// How long past --timeout a reload may still finish before the process is ended without it.
constexpr std::chrono::seconds kTimeoutGrace{2};

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int run(const WatchArgs& args, const GlobalOptions& global) {
  using clock = std::chrono::steady_clock;
  ensureWritableDirectory(args.output_dir);
  // From the start: a stop during the first render (a long simulation) ends it between GPU
  // submissions too (StopRequested; main exits 0).
  installStopSignalHandlers();
  CommandContext context(global);
  ReloadOptions options;
  options.scene_file = args.scene;
  SceneOverrides overrides = args.overrides;
  options.load_scene = [overrides, &device = context.device()](const std::filesystem::path& file) {
    SceneDesc scene = applyOverrides(loadSceneFile(file), overrides);
    dropModesDeviceLacks(scene, device);
    return scene;
  };
  options.rebuild_mips = args.rebuild_mips;
  auto start = clock::now();
  ReloadController controller(context.device(), context.shaders(), options);
  size_t images = renderAll(controller, args.output_dir);
  std::cout << std::fixed << std::setprecision(1) << "watch: wrote " << images << " images of "
            << controller.scene().name << " into " << args.output_dir << " in " << millisecondsSince(start)
            << " ms; watching " << context.shaders().shaderDir().string() << " and " << args.scene << std::endl;

  const auto watch_start = clock::now();
  const auto limit = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(args.timeout_s));
  // The loop looks at --timeout between reloads; a reload that takes longer (a long simulation,
  // a slow decoder) must not hold the process past it. A moment after the limit this thread
  // ends the process (exit 0, as the timeout promises) with a line saying a reload was cut.
  std::mutex watchdog_mutex;
  std::condition_variable watchdog_wake;
  bool loop_done = false;
  std::thread watchdog;
  if (args.timeout_s > 0)
    watchdog = std::thread([&] {
      std::unique_lock lock(watchdog_mutex);
      if (watchdog_wake.wait_until(lock, watch_start + limit + kTimeoutGrace, [&] { return loop_done; })) return;
      std::cout << std::flush;
      std::cerr << "watch: --timeout passed while a reload was still running; stopped without waiting for it\n";
      std::_Exit(kExitOk);
    });
  auto stop_watchdog = [&] {
    if (!watchdog.joinable()) return;
    {
      std::lock_guard lock(watchdog_mutex);
      loop_done = true;
    }
    watchdog_wake.notify_one();
    watchdog.join();
  };
  struct OnExit {
    std::function<void()> run;
    ~OnExit() { run(); }
  } stop_watchdog_on_exception{stop_watchdog};
  uint64_t reloads = 0;
  while (!stopRequested() && (args.max_reloads == 0 || reloads < args.max_reloads)) {
    auto wait = std::chrono::milliseconds(250);
    if (args.timeout_s > 0) {
      auto left = watch_start + limit - clock::now();
      if (left <= clock::duration::zero()) break;
      wait = std::min(wait, std::chrono::duration_cast<std::chrono::milliseconds>(left) + std::chrono::milliseconds(1));
    }
    std::optional<ReloadReport> report;
    try {
      report = controller.poll(wait);
    } catch (const StopRequested&) {  // SIGINT/SIGTERM in the middle of a reload's GPU work
      break;
    }
    if (!report) continue;
    ++reloads;
    if (report->ok) {
      auto render_start = clock::now();
      try {
        images = renderAll(controller, args.output_dir);
        report->note = std::to_string(images) + " images written";
      } catch (const InputError& e) {
        report->ok = false;
        report->error = std::string(e.what()) + "\n";
      } catch (const OutputError& e) {  // a full disk: the images of the last good write stay
        report->ok = false;
        report->error = std::string(e.what()) + "\n";
      } catch (const StopRequested&) {
        break;
      }
      report->milliseconds += millisecondsSince(render_start);
    }
    std::cout << formatReloadReport(*report, reloads) << std::flush;
  }
  stop_watchdog();
  std::cout << "watch: stopped after " << reloads << " reloads" << std::endl;
  context.checkValidationClean();
  return kExitOk;
}

}  // namespace

std::function<int()> addWatchCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<WatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "watch",
      "Render a scene's images into DIR, then watch the shader folder (--shader-dir) and the scene file and "
      "re-render on every change, printing one line per reload: 'reload N: ok in T ms; ...' or "
      "'reload N: error ...: file:line: message' (the last good shaders, scene and images stay)");
  cmd->add_option("scene", args->scene, "Scene file (JSON, see scenes/README.md)")->required();
  cmd->add_option("-o,--output", args->output_dir, "Output folder (created if missing)")->capture_default_str();
  addOverrideOptions(*cmd, args->overrides);
  cmd->add_flag("--rebuild-mips", args->rebuild_mips,
                "Build mip chains on the device even for texture files that store their own MIP levels");
  cmd->add_option("--max-reloads", args->max_reloads, "Exit (0) after N reloads, successful or not (default: no limit)")
      ->check(finitePositive());
  cmd->add_option("--timeout", args->timeout_s,
                  "Exit (0) after watching for S seconds (default: until Ctrl-C or SIGTERM)")
      ->check(finitePositive());
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
