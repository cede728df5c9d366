// The check command: its arguments and the table and messages it prints; the golden workflow
// itself (finding goldens, verdicts, failure files, approval) is eval/golden_check.
#include "cli/check_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cli/command_context.h"
#include "cli/scene_names.h"
#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "eval/failure_index.h"
#include "eval/golden_check.h"
#include "eval/image_writer.h"
#include "eval/run_info.h"
#include "render/device_fit.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"

namespace tf {

namespace {

namespace fs = std::filesystem;

struct CheckArgs {
  std::vector<std::string> scenes;
  std::string golden_dir;
  std::string output_dir = "out/check";
  std::string size;
  bool update = false;
  bool write_actual = false;
  std::string json;
};

// The table's name columns, as wide as the longest scene and mode name.
struct CheckColumns {
  int scene = 5;  // "scene"
  int mode = 4;   // "mode"
};

std::string checkHeader(const CheckColumns& w) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %5s %9s %10s  %s", w.scene, "scene", w.mode, "mode", "max", "beyond",
                "beyond%", "result");
  return line;
}

std::string checkRow(const CheckColumns& w, const std::string& scene, const std::string& mode,
                     const GoldenComparison& c, const std::string& result) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %5d %9llu %9.4f%%  %s", w.scene, scene.c_str(), w.mode, mode.c_str(),
                c.max_difference, static_cast<unsigned long long>(c.beyond), 100.0 * c.fraction, result.c_str());
  return line;
}

void printFailure(const SceneDesc& scene, const std::string& mode, GoldenVerdict verdict, const fs::path& base,
                  const GoldenFailureNote& note) {
  if (verdict != GoldenVerdict::BeyondTolerance) {
    std::cerr << "texfilter: check: " << scene.name << ": " << mode << ": " << note.message << "\n";
    return;
  }
  std::cerr << "texfilter: check: " << scene.name << " (" << scene.file.string() << "): " << mode << ": "
            << note.message << "; see " << base.string() << kSideBySideSuffix << " (expected | actual | difference)\n"
            << "texfilter: check: " << scene.name << ": " << mode << ": " << note.worst_pixel << "\n";
}

int run(const CheckArgs& args, const GlobalOptions& global) {
  const fs::path golden_root(args.golden_dir);
  checkGoldenRootNotAFile(golden_root, args.golden_dir);
  SceneOverrides overrides;
  overrides.size = args.size;
  // Goldens live in GOLDEN/<scene name>: inside GOLDEN, one per scene.
  std::vector<SceneDesc> scenes = loadScenesForOutput(args.scenes, overrides);
  if (!args.update) checkGoldenRootHoldsScenes(golden_root, args.golden_dir, scenes);
  // Sizes and tolerances are read (and so validated) before anything is rendered.
  std::vector<GoldenSet> goldens;
  for (auto& scene : scenes) {
    goldens.push_back(loadGoldenSet(golden_root, scene));
    if (args.size.empty())
      if (auto size = goldenSize(goldens.back())) std::tie(scene.width, scene.height) = *size;
  }
  ensureWritableDirectory(args.output_dir);
  if (args.update) ensureWritableDirectory(golden_root);

  CommandContext context(global);
  // A mode this device cannot run is skipped (one warning line), and its golden is not stale.
  std::vector<std::vector<std::string>> skipped;
  for (auto& scene : scenes) skipped.push_back(dropModesDeviceLacks(scene, context.device()));
  const RunInfo run_info = collectRunInfo(&context.device());
  bool all_pass = true;
  size_t approved = 0, removed = 0;
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  CheckColumns columns;
  for (size_t s = 0; s < scenes.size(); ++s) {
    columns.scene = std::max(columns.scene, int(scenes[s].name.size()));
    for (const auto& mode : scenes[s].filters) columns.mode = std::max(columns.mode, int(mode.name.size()));
    for (const auto& golden : goldens[s].files) columns.mode = std::max(columns.mode, int(golden.first.size()));
  }
  std::cout << checkHeader(columns) << "\n";
  for (size_t s = 0; s < scenes.size(); ++s) {
    const SceneDesc& scene = scenes[s];
    const GoldenSet& set = goldens[s];
    std::vector<FilterMode> modes = scene.filters;
    SceneRenderer renderer(context.device(), context.shaders(), scene, modes);
    std::set<std::string> rendered(skipped[s].begin(), skipped[s].end());
    for (const auto& mode : modes) {
      rendered.insert(mode.name);
      RenderedImage image = renderer.render(mode);
      const ActualImage actual{image.width, image.height, encodeSrgb8(image.rgba)};
      const fs::path base = fs::path(args.output_dir) / (scene.name + "-" + mode.name);
      const ImageTags tags{scene.name, mode.name, run_info.device};
      if (!args.update) removeEarlierFailure(base);
      if (args.write_actual) writePngRgba8(base.string() + ".png", actual.width, actual.height, actual.rgba, tags);
      if (args.update) {
        approveGolden(set, scene.name, mode.name, actual);
        ++approved;
        continue;
      }
      const GoldenJudgement judgement = judgeAgainstGolden(set, mode.name, actual);
      if (judgement.verdict != GoldenVerdict::NoGolden)
        results.push_back(goldenResultJson(scene.name, mode.name, judgement, set.tolerance));
      std::cout << checkRow(columns, scene.name, mode.name, judgement.comparison, goldenVerdictLabel(judgement.verdict))
                << "\n";
      if (judgement.verdict == GoldenVerdict::Pass) continue;
      all_pass = false;
      const GoldenFailureNote note =
          writeGoldenFailure(judgement, scene, mode.name, base, actual, set.tolerance, tags, run_info);
      printFailure(scene, mode.name, judgement.verdict, base, note);
    }
    // Goldens of modes the scene no longer lists.
    for (const auto& [mode, file] : staleGoldens(set, rendered)) {
      if (args.update) {
        removeStaleGolden(file);
        ++removed;
        continue;
      }
      all_pass = false;
      std::cout << checkRow(columns, scene.name, mode, {}, goldenVerdictLabel(GoldenVerdict::Stale)) << "\n";
      const std::string message =
          writeStaleGoldenRecord(scene, mode, file, fs::path(args.output_dir) / (scene.name + "-" + mode), run_info);
      std::cerr << "texfilter: check: " << scene.name << ": " << message << "\n";
    }
    if (args.update) writeToleranceIfMissing(set);
  }
  if (args.update)
    std::cout << "approved " << approved << " image(s) as goldens under " << golden_root.string() << " (removed "
              << removed << " stale)\n";
  if (!args.json.empty()) {
    nlohmann::ordered_json report{
        {"format_version", kReportFormatVersion}, {"run", runInfoJson(run_info)}, {"results", results}};
    writeTextAtomically(args.json, report.dump(2) + "\n");
  }
  if (!args.update) {
    const size_t failures = writeFailureIndex(args.output_dir);
    if (failures)
      std::cerr << "texfilter: check: " << failures << " failure(s) in " << args.output_dir << "; open "
                << (fs::path(args.output_dir) / kFailureIndexName).string() << "\n";
  }
  context.checkValidationClean();
  return all_pass ? kExitOk : kExitToleranceFailed;
}

}  // namespace

std::function<int()> addCheckCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Render each scene with each of its modes and compare with the golden PNGs DIR/<scene>/<mode>.png, within "
      "DIR/<scene>/tolerance.json (max_channel_difference in 8-bit steps, default 5; max_fraction_beyond, default "
      "0.001). On a failure OUTPUT/<scene>-<mode>-side-by-side.png shows expected | actual | difference (pixels beyond "
      "the "
      "tolerance boxed), the expected and actual images are written beside it, and OUTPUT/index.html lists every "
      "failure in the folder; exit 1");
  addSceneFilesArgument(*cmd, args->scenes);
  cmd->add_option("--golden", args->golden_dir, "Folder of the golden images, one subfolder per scene")->required();
  cmd->add_flag("--update", args->update,
                "Approve: write the current images as the goldens (and a default tolerance.json where none is), "
                "remove goldens of modes a scene no longer lists");
  cmd->add_option("-o,--output", args->output_dir, "Folder for the failures' pictures and index.html")
      ->capture_default_str();
  cmd->add_option("--size", args->size,
                  "Render at WxH (default: the size of the scene's goldens; with --update and no goldens yet, the "
                  "scene's own)");
  cmd->add_flag("--write-actual", args->write_actual,
                "Also write every rendered image, passing or not, as OUTPUT/<scene>-<mode>.png");
  cmd->add_option("--json", args->json, "Also write every comparison's numbers as JSON to this file");
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
