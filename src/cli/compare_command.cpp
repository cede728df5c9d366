// The compare command: images, an amplified difference, a table, and JSON.
#include "cli/compare_command.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "eval/compare.h"
#include "eval/image_writer.h"
#include "scene/scene_parser.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

constexpr float kDifferenceGain = 10.0f;

struct CompareArgs {
  std::vector<std::string> scenes;
  std::string output_dir = "out/compare";
  std::string json;
  SceneOverrides overrides;
};

std::string row(const std::string& scene, const PairResult& r) {
  char line[512];
  std::snprintf(line, sizeof(line), "%-18s %-20s %-22s %8.5f %8.5f %7.2f %9.4f%%  %s", scene.c_str(), r.custom.c_str(),
                r.hardware.c_str(), r.metrics.max_abs, r.metrics.rmse, r.metrics.psnr, 100.0 * r.outside_fraction,
                r.pass ? "pass" : "FAIL");
  return line;
}

int run(const CompareArgs& args, const GlobalOptions& global) {
  std::vector<SceneDesc> scenes;
  for (const auto& file : args.scenes) scenes.push_back(applyOverrides(loadSceneFile(file), args.overrides));
  ensureWritableDirectory(args.output_dir);
  Device device(global.deviceOptions());
  ShaderLibrary shaders(global.shader_dir.empty() ? defaultShaderDir() : std::filesystem::path(global.shader_dir));
  nlohmann::json report = nlohmann::json::array();
  bool all_pass = true;
  std::cout << "scene              custom               hardware                  max      rmse    psnr   outside   result\n";
  for (const auto& scene : scenes) {
    auto modes = comparedModes(scene);
    if (modes.empty()) {
      std::cout << scene.name << ": no listed filter mode has a hardware twin; nothing compared\n";
      continue;
    }
    auto results = compareScene(device, shaders, scene, modes, [&](const ComparedImages& images) {
      auto base = std::filesystem::path(args.output_dir) / (scene.name + "-" + images.result.custom);
      writePngSrgb(base.string() + ".png", images.custom.width, images.custom.height, images.custom.rgba);
      auto hw = std::filesystem::path(args.output_dir) / (scene.name + "-" + images.result.hardware);
      writePngSrgb(hw.string() + ".png", images.hardware.width, images.hardware.height, images.hardware.rgba);
      auto diff = differenceImage(images.custom.rgba, images.hardware.rgba, kDifferenceGain);
      writePngSrgb(base.string() + "-vs-hw-diff.png", images.custom.width, images.custom.height, diff);
    });
    for (const auto& r : results) {
      std::cout << row(scene.name, r) << "\n";
      if (!r.pass) {
        all_pass = false;
        std::cerr << "texfilter: " << scene.name << ": " << r.custom << " vs " << r.hardware
                  << " is outside its tolerance (" << r.criterion << ")\n";
      }
      report.push_back({{"scene", scene.name},
                        {"custom", r.custom},
                        {"hardware", r.hardware},
                        {"max_abs", r.metrics.max_abs},
                        {"rmse", r.metrics.rmse},
                        {"psnr", std::isfinite(r.metrics.psnr) ? nlohmann::json(r.metrics.psnr) : nlohmann::json("inf")},
                        {"pixels_outside", r.outside},
                        {"fraction_outside", r.outside_fraction},
                        {"non_finite_pixels", r.metrics.non_finite},
                        {"criterion", r.criterion},
                        {"fuzzy", r.fuzzy},
                        {"pass", r.pass}});
    }
  }
  std::cout << "images and amplified (x" << kDifferenceGain << ") differences: " << args.output_dir << "\n";
  if (!args.json.empty()) writeTextAtomically(args.json, report.dump(2) + "\n");
  checkValidationClean(device);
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
  cmd->add_option("scenes", args->scenes, "Scene files (JSON, see scenes/README.md)")->required();
  cmd->add_option("-o,--output", args->output_dir, "Folder for the images and difference images")->capture_default_str();
  cmd->add_option("--json", args->json, "Also write every number as JSON to this file");
  addOverrideOptions(*cmd, args->overrides);
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
