// The check command: golden images per scene and mode, a tolerance per scene.
#include "cli/check_command.h"

#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <tuple>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "eval/golden.h"
#include "eval/image_writer.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

namespace fs = std::filesystem;

constexpr int kDifferenceGain = 10;
constexpr const char* kToleranceFile = "tolerance.json";

struct CheckArgs {
  std::vector<std::string> scenes;
  std::string golden_dir;
  std::string output_dir = "out/check";
  std::string size;
  bool update = false;
  bool write_actual = false;
  std::string json;
};

// The golden PNGs of one scene: mode name -> file.
std::map<std::string, fs::path> goldenFiles(const fs::path& folder) {
  std::map<std::string, fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return files;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".png") files[entry.path().stem().string()] = entry.path();
  if (ec) throw InputError(folder.string() + ": cannot list the golden images: " + ec.message());
  return files;
}

// The size every golden of a scene has (they must agree); nothing when there are none.
std::optional<std::pair<uint32_t, uint32_t>> goldenSize(const std::map<std::string, fs::path>& files) {
  std::optional<std::pair<uint32_t, uint32_t>> size;
  fs::path first;
  for (const auto& [mode, file] : files) {
    Png8 png = readPng8(file);
    std::pair<uint32_t, uint32_t> s{png.width, png.height};
    if (size && *size != s)
      throw InputError(file.string() + ": is " + std::to_string(s.first) + "x" + std::to_string(s.second) + " but " +
                       first.string() + " is " + std::to_string(size->first) + "x" + std::to_string(size->second) +
                       "; a scene's goldens share one size (run with --update to re-approve)");
    size = s;
    first = file;
  }
  return size;
}

std::string row(const std::string& scene, const std::string& mode, const GoldenComparison& c, const std::string& result) {
  char line[512];
  std::snprintf(line, sizeof(line), "%-32s %-22s %5d %9llu %9.4f%%  %s", scene.c_str(), mode.c_str(), c.max_difference,
                static_cast<unsigned long long>(c.beyond), 100.0 * c.fraction, result.c_str());
  return line;
}

int run(const CheckArgs& args, const GlobalOptions& global) {
  const fs::path golden_root(args.golden_dir);
  std::error_code golden_ec;
  if (fs::exists(golden_root, golden_ec) && !fs::is_directory(golden_root, golden_ec))
    throw InputError(args.golden_dir + ": --golden: not a folder (goldens are kept as DIR/<scene>/<mode>.png)");
  SceneOverrides overrides;
  overrides.size = args.size;
  std::vector<SceneDesc> scenes;
  std::set<std::string> names;
  for (const auto& file : args.scenes) {
    SceneDesc scene = applyOverrides(loadSceneFile(file), overrides);
    if (!names.insert(scene.name).second)
      throw InputError(file + ": another scene given is also named '" + scene.name +
                       "' (goldens are kept per scene name, the file's stem)");
    scenes.push_back(std::move(scene));
  }
  // Sizes and tolerances are read (and so validated) before anything is rendered.
  std::vector<GoldenTolerance> tolerances;
  std::vector<std::map<std::string, fs::path>> goldens;
  for (auto& scene : scenes) {
    const fs::path folder = golden_root / scene.name;
    goldens.push_back(goldenFiles(folder));
    std::error_code ec;
    tolerances.push_back(fs::exists(folder / kToleranceFile, ec) ? loadTolerance(folder / kToleranceFile)
                                                                 : GoldenTolerance{});
    if (args.size.empty())
      if (auto size = goldenSize(goldens.back())) std::tie(scene.width, scene.height) = *size;
  }
  ensureWritableDirectory(args.output_dir);
  if (args.update) ensureWritableDirectory(golden_root);

  Device device(global.deviceOptions());
  ShaderLibrary shaders(global.shader_dir.empty() ? defaultShaderDir() : fs::path(global.shader_dir));
  bool all_pass = true;
  size_t approved = 0, removed = 0;
  nlohmann::json report = nlohmann::json::array();
  std::cout << "scene                            mode                     max    beyond    beyond%   result\n";
  for (size_t s = 0; s < scenes.size(); ++s) {
    const SceneDesc& scene = scenes[s];
    const GoldenTolerance& tolerance = tolerances[s];
    const fs::path folder = golden_root / scene.name;
    std::vector<FilterMode> modes = filterModesOf(scene);
    SceneRenderer renderer(device, shaders, scene, modes);
    std::set<std::string> rendered;
    for (const auto& mode : modes) {
      rendered.insert(mode.name);
      RenderedImage image = renderer.render(mode);
      std::vector<uint8_t> actual = encodeSrgb8(image.rgba);
      const fs::path base = fs::path(args.output_dir) / (scene.name + "-" + mode.name);
      if (args.write_actual) writePngRgba8(base.string() + ".png", image.width, image.height, actual);
      if (args.update) {
        ensureWritableDirectory(folder);
        writePngRgba8(folder / (mode.name + ".png"), image.width, image.height, actual);
        ++approved;
        continue;
      }
      auto golden_file = goldens[s].find(mode.name);
      if (golden_file == goldens[s].end()) {
        all_pass = false;
        writePngRgba8(base.string() + "-actual.png", image.width, image.height, actual);
        std::cout << row(scene.name, mode.name, {}, "NO GOLDEN") << "\n";
        std::cerr << "texfilter: check: " << scene.name << ": " << mode.name << ": no golden image "
                  << (folder / (mode.name + ".png")).string() << "; the image is " << base.string()
                  << "-actual.png (run with --update to approve it)\n";
        continue;
      }
      Png8 golden = readPng8(golden_file->second);
      GoldenComparison c = compareWithGolden(actual, image.width, image.height, golden, tolerance);
      report.push_back({{"scene", scene.name},
                        {"mode", mode.name},
                        {"golden", golden_file->second.string()},
                        {"max_difference", c.max_difference},
                        {"beyond", c.beyond},
                        {"pixels", c.pixels},
                        {"fraction", c.fraction},
                        {"max_channel_difference", tolerance.max_channel_difference},
                        {"max_fraction_beyond", tolerance.max_fraction_beyond},
                        {"pass", c.pass}});
      std::cout << row(scene.name, mode.name, c, c.pass ? "pass" : "FAIL") << "\n";
      if (c.pass) continue;
      all_pass = false;
      writePngRgba8(base.string() + "-actual.png", image.width, image.height, actual);
      if (!c.size_matches) {
        std::cerr << "texfilter: check: " << scene.name << ": " << mode.name << ": rendered " << image.width << "x"
                  << image.height << " but the golden " << golden_file->second.string() << " is " << golden.width
                  << "x" << golden.height << "; the image is " << base.string() << "-actual.png\n";
        continue;
      }
      writePngRgba8(base.string() + "-diff.png", image.width, image.height,
                    goldenDifferenceImage(actual, golden, tolerance, kDifferenceGain));
      char numbers[256];
      std::snprintf(numbers, sizeof(numbers), "%llu of %llu pixels (%.4f%%) differ by more than %d/255 (max %d/255); "
                    "at most %.4f%% may", static_cast<unsigned long long>(c.beyond),
                    static_cast<unsigned long long>(c.pixels), 100.0 * c.fraction, tolerance.max_channel_difference,
                    c.max_difference, 100.0 * tolerance.max_fraction_beyond);
      std::cerr << "texfilter: check: " << scene.name << " (" << scene.file.string() << "): " << mode.name << ": "
                << numbers << "; see " << base.string() << "-actual.png and " << base.string() << "-diff.png (x"
                << kDifferenceGain << ", red: beyond the tolerance)\n";
    }
    // Goldens of modes the scene no longer lists.
    for (const auto& [mode, file] : goldens[s]) {
      if (rendered.count(mode)) continue;
      if (args.update) {
        std::error_code ec;
        fs::remove(file, ec);
        if (ec) throw InputError(file.string() + ": cannot remove the stale golden: " + ec.message());
        ++removed;
        continue;
      }
      all_pass = false;
      std::cout << row(scene.name, mode, {}, "STALE") << "\n";
      std::cerr << "texfilter: check: " << scene.name << ": " << file.string()
                << " is the golden of a mode the scene does not list (run with --update to remove it)\n";
    }
    if (args.update && !fs::exists(folder / kToleranceFile))
      writeTextAtomically(folder / kToleranceFile, toleranceJson(tolerance));
  }
  if (args.update)
    std::cout << "approved " << approved << " image(s) as goldens under " << golden_root.string() << " (removed "
              << removed << " stale)\n";
  if (!args.json.empty()) writeTextAtomically(args.json, report.dump(2) + "\n");
  checkValidationClean(device);
  return all_pass ? kExitOk : kExitToleranceFailed;
}

}  // namespace

std::function<int()> addCheckCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Render each scene with each of its modes and compare with the golden PNGs DIR/<scene>/<mode>.png, within "
      "DIR/<scene>/tolerance.json (max_channel_difference in 8-bit steps, default 5; max_fraction_beyond, default "
      "0.001). On a failure the actual image and an amplified difference go to the output folder; exit 1");
  cmd->add_option("scenes", args->scenes, "Scene files (JSON, see scenes/README.md)")->required();
  cmd->add_option("--golden", args->golden_dir, "Folder of the golden images, one subfolder per scene")->required();
  cmd->add_flag("--update", args->update,
                "Approve: write the current images as the goldens (and a default tolerance.json where none is), "
                "remove goldens of modes a scene no longer lists");
  cmd->add_option("-o,--output", args->output_dir, "Folder for actual and difference images")->capture_default_str();
  cmd->add_option("--size", args->size,
                  "Render at WxH (default: the size of the scene's goldens; with --update and no goldens yet, the "
                  "scene's own)");
  cmd->add_flag("--write-actual", args->write_actual,
                "Also write every rendered image, passing or not, as OUTPUT/<scene>-<mode>.png");
  cmd->add_option("--json", args->json, "Also write every comparison's numbers as JSON to this file");
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
