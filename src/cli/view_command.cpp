// The view command.
#include "cli/view_command.h"

#include <memory>

#include "cli/command_context.h"
#include "cli/number_checks.h"
#include "cli/scene_overrides.h"
#include "cli/stop_signal.h"
#include "core/errors.h"
#include "scene/scene_parser.h"
#include "view/viewer.h"

namespace tf {

namespace {

struct ViewArgs {
  std::string scene;
  SceneOverrides overrides;
  bool rebuild_mips = false;
  uint64_t frames = 0;
  bool resize_test = false;
  std::vector<std::string> keys;
  std::string screenshot_dir = ".";
  float diff_gain = 8.0f;
};

int run(const ViewArgs& args, const GlobalOptions& global) {
  ViewerOptions options;
  options.scene_file = args.scene;
  SceneOverrides overrides = args.overrides;
  options.load_scene = [overrides](const std::filesystem::path& file) {
    return applyOverrides(loadSceneFile(file), overrides);
  };
  options.rebuild_mips = args.rebuild_mips;
  options.frames = args.frames;
  options.resize_test = args.resize_test;
  for (const auto& name : args.keys) options.keys.push_back(viewerKeyByName(name));
  options.screenshot_dir = args.screenshot_dir;
  options.diff_gain = args.diff_gain;
  Viewer viewer(options, global.deviceOptions(), shaderDirOf(global));
  installStopSignalHandlers();  // SIGINT/SIGTERM close the window between frames
  viewer.run();
  checkValidationClean(viewer.device());
  return kExitOk;
}

}  // namespace

std::function<int()> addViewCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Show a scene in a window (X11) with keys to switch filter modes and compare them; shaders and the "
      "scene file are hot-reloaded");
  cmd->add_option("scene", args->scene, "Scene file (JSON, see scenes/README.md)")->required();
  addOverrideOptions(*cmd, args->overrides);
  cmd->add_flag("--rebuild-mips", args->rebuild_mips,
                "Build mip chains on the device even for texture files that store their own MIP levels");
  cmd->add_option("--screenshot-dir", args->screenshot_dir, "Folder for the C key's PNG screenshots")
      ->capture_default_str();
  cmd->add_option("--diff-gain", args->diff_gain, "Amplification of the D key's difference image")
      ->capture_default_str()
      ->check(finitePositive());
  cmd->add_option("--frames", args->frames, "Exit (0) after N presented frames (tests, timing)")
      ->check(finitePositive());
  cmd->add_flag("--resize-test", args->resize_test, "Resize the window every few frames (tests the swapchain)");
  cmd->add_option("--keys", args->keys,
                  "Press these keys one per frame from the start, e.g. right,t,s,d,p,+,-,c "
                  "(names: right left t s d p + - r c h q escape)")
      ->delimiter(',');
  cmd->footer(viewerKeyHelp() +
              "\nExit codes: 0 closed (or --frames reached), 2 bad scene or option, 3 no display or Vulkan "
              "failure (without a display use 'texfilter watch').");
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
