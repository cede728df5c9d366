// The compare command: images, an amplified difference, a table, JSON and JUnit.
#include "cli/compare_command.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command_context.h"
#include "cli/scene_names.h"
#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "core/number_text.h"
#include "eval/compare.h"
#include "eval/heat_map.h"
#include "eval/image_writer.h"
#include "eval/junit_report.h"
#include "eval/run_info.h"
#include "render/device_fit.h"
#include "scene/scene_parser.h"

namespace tf {

namespace {

struct CompareArgs {
  std::vector<std::string> scenes;
  std::string output_dir = "out/compare";
  std::string json;
  std::string junit;
  SceneOverrides overrides;
};

// The failure line: the criterion, and for a fuzzy pair the PSNR measured beside the bound.
std::string failureText(const PairResult& r) {
  std::string text = r.custom + " vs " + r.hardware + " is outside its tolerance (" + r.criterion + ")";
  if (r.fuzzy)
    text += ": measured " + (std::isfinite(r.metrics.psnr) ? formatNumber("%.2f", r.metrics.psnr) + " dB" : "inf dB");
  if (r.metrics.non_finite) text += "; " + std::to_string(r.metrics.non_finite) + " NaN/Inf pixel(s)";
  return text;
}

// The table's name columns, as wide as the longest name in them.
struct CompareColumns {
  int scene = 5, custom = 6, hardware = 8;  // "scene", "custom", "hardware"
};

std::string compareHeader(const CompareColumns& w) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %-*s %8s %8s %7s %10s  %s", w.scene, "scene", w.custom, "custom",
                w.hardware, "hardware", "max", "rmse", "psnr", "outside", "result");
  return line;
}

std::string compareRow(const CompareColumns& w, const std::string& scene, const PairResult& r) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %-*s %8.5f %8.5f %7.2f %9.4f%%  %s", w.scene, scene.c_str(), w.custom,
                r.custom.c_str(), w.hardware, r.hardware.c_str(), r.metrics.max_abs, r.metrics.rmse, r.metrics.psnr,
                100.0 * r.outside_fraction,
                (std::string(r.pass ? "pass" : "FAIL") + (r.fuzzy ? " (fuzzy)" : "")).c_str());
  return line;
}

int run(const CompareArgs& args, const GlobalOptions& global) {
  // Images are DIR/<scene name>-<mode>: one set per scene.
  std::vector<SceneDesc> scenes = loadScenesForOutput(args.scenes, args.overrides);
  ensureWritableDirectory(args.output_dir);
  CommandContext context(global);
  for (auto& scene : scenes) dropModesDeviceLacks(scene, context.device());
  const RunInfo run_info = collectRunInfo(&context.device());
  nlohmann::ordered_json report_results = nlohmann::ordered_json::array();
  bool all_pass = true;
  std::vector<JunitCase> cases;
  CompareColumns columns;
  for (const auto& scene : scenes) {
    columns.scene = std::max(columns.scene, int(scene.name.size()));
    for (const auto& mode : comparedModes(scene)) {
      columns.custom = std::max(columns.custom, int(mode.name.size()));
      if (auto twin = hardwarePartner(mode, scene.declared_filter_modes))
        columns.hardware = std::max(columns.hardware, int(twin->name.size()));
    }
  }
  std::cout << compareHeader(columns) << "\n";
  for (const auto& scene : scenes) {
    auto modes = comparedModes(scene);
    if (modes.empty()) {
      std::cout << scene.name << ": no listed filter mode has a hardware twin; nothing compared\n";
      continue;
    }
    auto results = compareScene(context.device(), context.shaders(), scene, modes, [&](const ComparedImages& images) {
      auto base = std::filesystem::path(args.output_dir) / (scene.name + "-" + images.result.custom);
      writePngSrgb(base.string() + ".png", images.custom.width, images.custom.height, images.custom.rgba,
                   {scene.name, images.result.custom, run_info.device});
      auto hw = std::filesystem::path(args.output_dir) / (scene.name + "-" + images.result.hardware);
      writePngSrgb(hw.string() + ".png", images.hardware.width, images.hardware.height, images.hardware.rgba,
                   {scene.name, images.result.hardware, run_info.device});
      // The scale comes from the data (nothing clips) and is drawn under the picture.
      OIIO::ImageBuf diff = linearDifferencePicture(
          images.custom.rgba, images.hardware.rgba, int(images.custom.width), int(images.custom.height),
          "max |" + images.result.custom + " - " + images.result.hardware + "| of RGB, linear");
      writePngRgba8(base.string() + "-vs-hw-diff.png", uint32_t(diff.spec().width), uint32_t(diff.spec().height),
                    rgba8Bytes(diff),
                    {scene.name, images.result.custom + " - " + images.result.hardware, run_info.device});
    });
    for (const auto& r : results) {
      std::cout << compareRow(columns, scene.name, r) << "\n";
      JunitCase c;
      c.suite = scene.name;
      c.name = r.custom + " vs " + r.hardware;
      c.seconds = 0;
      if (!r.pass) {
        all_pass = false;
        std::cerr << "texfilter: " << scene.name << ": " << failureText(r) << "\n";
        c.outcome = JunitCase::Outcome::Failure;
        c.type = r.fuzzy ? "psnr" : "conformance";
        c.message = failureText(r);
        const auto base = std::filesystem::path(args.output_dir) / (scene.name + "-" + r.custom);
        c.details = c.message + "\nmax |difference| " + formatNumber("%.6g", r.metrics.max_abs) + ", RMSE " +
                    formatNumber("%.6g", r.metrics.rmse) + ", " + std::to_string(r.outside) +
                    " pixel(s) outside the bound\ndifference: " + base.string() + "-vs-hw-diff.png\n";
      }
      cases.push_back(c);
      report_results.push_back(
          {{"scene", scene.name},
           {"custom", r.custom},
           {"hardware", r.hardware},
           {"max_abs", r.metrics.max_abs},
           {"rmse", r.metrics.rmse},
           // null when the images are identical (PSNR infinite): JSON has no infinity.
           {"psnr", std::isfinite(r.metrics.psnr) ? nlohmann::ordered_json(r.metrics.psnr) : nullptr},
           {"pixels_outside", r.outside},
           {"fraction_outside", r.outside_fraction},
           {"non_finite_pixels", r.metrics.non_finite},
           {"out_of_range_pixels", r.metrics.out_of_range},
           {"criterion", r.criterion},
           {"fuzzy", r.fuzzy},
           {"pass", r.pass}});
    }
  }
  std::cout << "images and differences (viridis over 0 to a scale chosen from each pair, drawn under it): "
            << args.output_dir << "\n";
  if (!args.json.empty()) {
    nlohmann::ordered_json report{
        {"format_version", kReportFormatVersion}, {"run", runInfoJson(run_info)}, {"results", report_results}};
    writeTextAtomically(args.json, report.dump(2) + "\n");
  }
  if (!args.junit.empty()) writeJunit(args.junit, "texfilter compare", cases, run_info);
  context.checkValidationClean();
  return all_pass ? kExitOk : kExitToleranceFailed;
}

}  // namespace

std::function<int()> addCompareCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Render each custom mode next to its hardware twin and check it: nearest, bilinear, the mip-nearest pair and "
      "trilinear against the conformance-style bound (zero pixels outside), aniso-N against hw-aniso-N with a fuzzy "
      "PSNR >= 25 dB bound. Exit 1 when a pair fails");
  addSceneFilesArgument(*cmd, args->scenes);
  cmd->add_option("-o,--output", args->output_dir, "Folder for the images and difference images")
      ->capture_default_str();
  cmd->add_option("--json", args->json, "Also write every number as JSON to this file");
  cmd->add_option("--junit", args->junit,
                  "Also write JUnit XML to this file: one testsuite per scene, one testcase per pair, a failure with "
                  "its criterion, numbers and difference picture");
  addOverrideOptions(*cmd, args->overrides);
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
