// The check command: its arguments and the table and messages it prints; the golden workflow
// itself (finding goldens, verdicts, failure files, approval) is eval/golden_check.
#include "cli/check_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cli/command_context.h"
#include "cli/scene_names.h"
#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "eval/failure_index.h"
#include "eval/golden_check.h"
#include "eval/image_metrics.h"
#include "eval/image_writer.h"
#include "eval/junit_report.h"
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
  std::string junit;
};

// The table's name columns, as wide as the longest scene and mode name.
struct CheckColumns {
  int scene = 5;  // "scene"
  int mode = 4;   // "mode"
};

std::string checkHeader(const CheckColumns& w) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %5s %9s %10s %8s %8s  %s", w.scene, "scene", w.mode, "mode", "max",
                "beyond", "beyond%", "outside", "nan/inf", "result");
  return line;
}

// Numbers where they exist, "-" where they do not (no golden, a stale golden, another size).
std::string checkRow(const CheckColumns& w, const CheckResult& r) {
  char max[16] = "-", beyond[32] = "-", percent[32] = "-", outside[32] = "-", nan[32] = "-";
  if (r.comparison && r.comparison->size_matches) {
    std::snprintf(max, sizeof(max), "%d", r.comparison->max_difference);
    std::snprintf(beyond, sizeof(beyond), "%llu", static_cast<unsigned long long>(r.comparison->beyond));
    std::snprintf(percent, sizeof(percent), "%.4f%%", 100.0 * r.comparison->fraction);
  }
  if (r.range) {
    std::snprintf(outside, sizeof(outside), "%llu", static_cast<unsigned long long>(r.range->out_of_range));
    std::snprintf(nan, sizeof(nan), "%llu", static_cast<unsigned long long>(r.range->non_finite));
  }
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %5s %9s %10s %8s %8s  %s", w.scene, r.scene.c_str(), w.mode,
                r.mode.c_str(), max, beyond, percent, outside, nan, goldenVerdictLabel(r.verdict));
  return line;
}

void printResultMessage(const CheckResult& r, const fs::path& base) {
  if (r.verdict == GoldenVerdict::Pass) return;
  const char* level = r.verdict == GoldenVerdict::Warn ? "warning: " : "";
  if (r.verdict != GoldenVerdict::Fail) {
    std::cerr << "texfilter: check: " << level << r.scene << ": " << r.mode << ": " << r.message << "\n";
    return;
  }
  std::cerr << "texfilter: check: " << r.scene << " (" << r.scene_file << "): " << r.mode << ": " << r.message
            << "; see " << base.string() << kSideBySideSuffix << " (expected | actual | difference)\n"
            << "texfilter: check: " << r.scene << ": " << r.mode << ": " << r.worst_pixel << "\n";
}

JunitCase junitCase(const CheckResult& r, const fs::path& output) {
  JunitCase c;
  c.suite = r.scene;
  c.name = r.mode;
  c.seconds = r.seconds;
  c.type = goldenVerdictName(r.verdict);
  if (r.verdict == GoldenVerdict::Warn) c.output = "warning: " + r.message;
  if (!goldenVerdictFails(r.verdict)) return c;
  c.outcome = r.verdict == GoldenVerdict::Error ? JunitCase::Outcome::Error : JunitCase::Outcome::Failure;
  // The message is what a CI server shows first: the reasons, the worst pixel and the picture.
  c.message = r.message;
  if (!r.worst_pixel.empty()) c.message += "; " + r.worst_pixel;
  for (const auto& [label, file] : r.images)
    if (label == "side_by_side") c.message += "; see " + (output / file).string();
  c.details = r.message + "\n";
  if (!r.worst_pixel.empty()) c.details += r.worst_pixel + " (expected vs actual)\n";
  for (const auto& [label, file] : r.images) c.details += label + ": " + (output / file).string() + "\n";
  if (!r.golden.empty()) c.details += "golden: " + r.golden.string() + "\n";
  return c;
}

// The command that approves this run's images: the same command line with --update (and the
// driver the images came from, where an ICD was chosen through the environment).
std::string approveCommand() {
  std::string prefix;
  for (const char* variable : {"VK_ICD_FILENAMES", "VK_DRIVER_FILES"})
    if (const char* value = std::getenv(variable); value && *value)
      prefix += std::string(variable) + "=" + shellQuoted(value) + " ";
  const std::string line = commandLine();
  return prefix + (line.empty() ? "texfilter check ..." : line) + " --update";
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
  std::optional<GoldenFolderLock> lock;
  if (args.update) {
    ensureWritableDirectory(golden_root);
    lock.emplace(golden_root);
    // Every file --update will write, checked before anything is rendered or approved.
    for (size_t s = 0; s < scenes.size(); ++s) {
      for (const auto& mode : scenes[s].filters)
        checkApprovalTarget(goldens[s], goldens[s].folder / (mode.name + ".png"));
      const fs::path tolerance = goldens[s].folder / kToleranceFile;
      if (!fs::exists(tolerance)) checkApprovalTarget(goldens[s], tolerance);  // one that exists is only read
    }
  }
  const fs::path output(args.output_dir);
  clearPreviousCheckRun(output);

  CommandContext context(global);
  // A mode this device cannot run is skipped (one warning line), and its golden is not stale.
  std::vector<std::vector<std::string>> skipped;
  for (auto& scene : scenes) skipped.push_back(dropModesDeviceLacks(scene, context.device()));
  const RunInfo run_info = collectRunInfo(&context.device());
  size_t approved = 0, removed = 0;
  std::vector<CheckResult> results;
  std::vector<std::string> written;  // file names in the output folder
  CheckColumns columns;
  for (size_t s = 0; s < scenes.size(); ++s) {
    columns.scene = std::max(columns.scene, int(scenes[s].name.size()));
    for (const auto& mode : scenes[s].filters) columns.mode = std::max(columns.mode, int(mode.name.size()));
    for (const auto& golden : goldens[s].files) columns.mode = std::max(columns.mode, int(golden.first.size()));
  }
  if (!args.update) std::cout << checkHeader(columns) << "\n";
  for (size_t s = 0; s < scenes.size(); ++s) {
    const SceneDesc& scene = scenes[s];
    const GoldenSet& set = goldens[s];
    std::vector<FilterMode> modes = scene.filters;
    SceneRenderer renderer(context.device(), context.shaders(), scene, modes);
    std::set<std::string> rendered(skipped[s].begin(), skipped[s].end());
    for (const auto& mode : modes) {
      rendered.insert(mode.name);
      const auto start = std::chrono::steady_clock::now();
      CheckResult result;
      result.scene = scene.name;
      result.scene_file = scene.file.string();
      result.mode = mode.name;
      const fs::path base = output / (scene.name + "-" + mode.name);
      RenderedImage image;
      try {
        image = renderer.render(mode);
      } catch (const InputError& e) {
        result.verdict = GoldenVerdict::Error;
        result.message = e.what();
        std::cout << checkRow(columns, result) << "\n";
        printResultMessage(result, base);
        results.push_back(result);
        continue;
      }
      const ActualImage actual{image.width, image.height, encodeSrgb8(image.rgba)};
      const ImageTags tags{scene.name, mode.name, run_info.device};
      if (args.write_actual) {
        writePngRgba8(base.string() + ".png", actual.width, actual.height, actual.rgba, tags);
        written.push_back(base.filename().string() + ".png");
      }
      if (args.update) {
        approveGolden(set, scene.name, mode.name, actual);
        ++approved;
        continue;
      }
      result.range = countOutOfRange(image.rgba);
      const GoldenJudgement judgement = judgeAgainstGolden(set, mode.name, actual, *result.range);
      result.verdict = judgement.verdict;
      result.golden = judgement.golden;
      if (judgement.verdict != GoldenVerdict::NoGolden) {
        result.comparison = judgement.comparison;
        result.tolerance = judgement.tolerance;
      }
      if (judgement.verdict == GoldenVerdict::Warn) result.message = goldenWarning(judgement, *result.range);
      if (goldenVerdictFails(judgement.verdict))
        writeGoldenFailure(judgement, scene, base, actual, tags, run_info, result);
      result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << checkRow(columns, result) << "\n";
      printResultMessage(result, base);
      for (const auto& [label, file] : result.images) written.push_back(file);
      results.push_back(result);
    }
    // Goldens of modes the scene no longer lists.
    for (const auto& [mode, file] : staleGoldens(set, rendered)) {
      if (args.update) {
        removeStaleGolden(file);
        ++removed;
        continue;
      }
      CheckResult result;
      result.scene = scene.name;
      result.scene_file = scene.file.string();
      result.mode = mode;
      result.verdict = GoldenVerdict::Stale;
      result.golden = file;
      writeStaleGoldenRecord(scene, file, output / (scene.name + "-" + mode), run_info, result);
      std::cout << checkRow(columns, result) << "\n";
      printResultMessage(result, output / (scene.name + "-" + mode));
      for (const auto& [label, name] : result.images) written.push_back(name);
      results.push_back(result);
    }
    if (args.update) writeToleranceIfMissing(set);
  }
  if (args.update)
    std::cout << "approved " << approved << " image(s) as goldens under " << golden_root.string() << " (removed "
              << removed << " stale)\n";
  size_t failures = 0, warnings = 0, errors = 0;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& r : results) {
    failures += goldenVerdictFails(r.verdict);
    warnings += r.verdict == GoldenVerdict::Warn;
    errors += r.verdict == GoldenVerdict::Error;
    rows.push_back(checkResultJson(r));
  }
  nlohmann::ordered_json report{{"format_version", kReportFormatVersion},
                                {"run", runInfoJson(run_info)},
                                {"summary",
                                 {{"results", results.size()},
                                  {"failures", failures},
                                  {"warnings", warnings},
                                  {"errors", errors},
                                  {"output", output.string()}}},
                                {"results", rows}};
  if (!args.update) {
    writeCheckIndex(output, report, approveCommand());
    written.push_back(kFailureIndexName);
  }
  if (!args.json.empty()) writeTextAtomically(args.json, report.dump(2) + "\n");
  if (!args.junit.empty()) {
    std::vector<JunitCase> cases;
    for (const auto& r : results) cases.push_back(junitCase(r, output));
    writeJunit(args.junit, "texfilter check", cases, run_info);
  }
  written.push_back(kCheckRunFile);
  report["files"] = written;
  writeTextAtomically(output / kCheckRunFile, report.dump(2) + "\n");
  if (!args.update) {
    std::cout << results.size() << " result(s): " << results.size() - failures - warnings << " pass, " << warnings
              << " warn, " << failures << " fail\n";
    if (failures || warnings)
      std::cerr << "texfilter: check: " << failures << " failure(s) and " << warnings
                << " warning(s) in this run; open " << (output / kFailureIndexName).string() << "\n";
  }
  context.checkValidationClean();
  return errors ? kExitBadInput : failures ? kExitToleranceFailed : kExitOk;
}

}  // namespace

std::function<int()> addCheckCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Render each scene with each of its modes and compare with the golden PNGs DIR/<scene>/<mode>.png, within "
      "DIR/<scene>/tolerance.json (scenes/README.md: a mode fails when more than max_fraction_beyond (0.001) of its "
      "pixels differ by more than max_channel_difference (5/255), when a fail_block x fail_block (3x3) patch all "
      "differs by more, or when a pixel differs by more than hard_max_channel_difference (255); it warns beyond "
      "warn_channel_difference (0); per mode or glob under \"modes\"). Prints a row per scene and mode with its "
      "verdict; OUTPUT holds this run only: OUTPUT/index.html, OUTPUT/check-run.json, and for a failure "
      "OUTPUT/<scene>-<mode>-side-by-side.png (expected | actual | difference) with the expected and actual "
      "images. Exit 0 when every mode passes or warns, 1 when one fails, 2 on bad input");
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
  cmd->add_option("--json", args->json,
                  "Also write every result (verdict pass, warn, fail, size_mismatch, no_golden, stale_golden or "
                  "error, and its numbers, null where none) as JSON to this file (OUTPUT/check-run.json holds the "
                  "same)");
  cmd->add_option("--junit", args->junit,
                  "Also write JUnit XML to this file: one testsuite per scene, one testcase per mode, a failure "
                  "with its message, worst pixel and pictures");
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
