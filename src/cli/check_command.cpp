// The check command: golden images per scene and mode, a tolerance per scene.
#include "cli/check_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <tuple>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "cli/scene_names.h"
#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "eval/failure_index.h"
#include "eval/golden.h"
#include "eval/golden_failure.h"
#include "eval/image_writer.h"
#include "eval/run_info.h"
#include "scene/filter_registry.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

namespace fs = std::filesystem;

constexpr const char* kToleranceFile = "tolerance.json";

// The files check writes for a failing image, by suffix after OUTPUT/<scene>-<mode>.
constexpr const char* kActualSuffix = "-actual.png";
constexpr const char* kExpectedSuffix = "-expected.png";
constexpr const char* kSideBySideSuffix = "-side-by-side.png";

struct CheckArgs {
  std::vector<std::string> scenes;
  std::string golden_dir;
  std::string output_dir = "out/check";
  std::string size;
  bool update = false;
  bool write_actual = false;
  std::string json;
};

// A golden is <mode>.png for a mode's canonical name (a built-in mode or one the scene declares):
// any other file in the folder is not ours, so it is neither compared, nor reported stale, nor
// removed by --update.
bool isGoldenName(const fs::path& file, const SceneDesc& scene) {
  if (file.extension() != ".png") return false;
  auto mode = parseFilterMode(file.stem().string(), scene.declared_filter_modes);
  return mode && mode->name == file.stem().string();
}

// The golden PNGs of one scene: mode name -> file.
std::map<std::string, fs::path> goldenFiles(const fs::path& folder, const SceneDesc& scene) {
  std::map<std::string, fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return files;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && isGoldenName(entry.path(), scene)) files[entry.path().stem().string()] = entry.path();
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

std::string fileName(const fs::path& base, const char* suffix) { return base.filename().string() + suffix; }

// A failure's files from an earlier run describe a failure that is gone once the image passes.
void removeEarlierFailure(const fs::path& base) {
  for (const char* suffix : {kActualSuffix, kExpectedSuffix, kSideBySideSuffix, kFailureRecordSuffix}) {
    std::error_code ec;
    fs::remove(base.string() + suffix, ec);
  }
}

// OUTPUT/<scene>-<mode>-failure.json, which the index page is built from.
void writeFailureRecord(const fs::path& base, nlohmann::ordered_json record, const RunInfo& run) {
  record["format_version"] = kReportFormatVersion;
  record["run"] = runInfoJson(run);
  writeTextAtomically(base.string() + kFailureRecordSuffix, record.dump(2) + "\n");
}

// The table's name columns, as wide as the longest scene and mode name.
struct Columns {
  int scene = 5;  // "scene"
  int mode = 4;   // "mode"
};

std::string header(const Columns& w) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %5s %9s %10s  %s", w.scene, "scene", w.mode, "mode", "max", "beyond",
                "beyond%", "result");
  return line;
}

std::string row(const Columns& w, const std::string& scene, const std::string& mode, const GoldenComparison& c,
                const std::string& result) {
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s %-*s %5d %9llu %9.4f%%  %s", w.scene, scene.c_str(), w.mode, mode.c_str(),
                c.max_difference, static_cast<unsigned long long>(c.beyond), 100.0 * c.fraction, result.c_str());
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
  for (const auto& file : args.scenes) scenes.push_back(applyOverrides(loadSceneFile(file), overrides));
  checkSceneNamesForOutput(scenes);  // goldens live in GOLDEN/<scene name>: inside GOLDEN, one per scene
  // A mistyped --golden is bad input, not a "NO GOLDEN" row per image: the folder must exist and
  // hold at least one of the scenes' folders (--update creates them).
  if (!args.update) {
    std::error_code ec;
    if (!fs::is_directory(golden_root, ec))
      throw InputError(args.golden_dir + ": --golden: " + (fs::exists(golden_root, ec) ? "not a folder" : "no such folder") +
                       " (expected DIR/<scene>/<mode>.png; --update creates it)");
    bool any = false;
    for (const auto& scene : scenes) any = any || fs::is_directory(golden_root / scene.name, ec);
    if (!any)
      throw InputError(args.golden_dir + ": --golden: holds no folder for " +
                       (scenes.size() == 1 ? "the scene '" + scenes[0].name + "'"
                                           : "any of the " + std::to_string(scenes.size()) + " scenes") +
                       " (expected DIR/<scene>/<mode>.png; --update approves new goldens)");
  }
  // Sizes and tolerances are read (and so validated) before anything is rendered.
  std::vector<GoldenTolerance> tolerances;
  std::vector<std::map<std::string, fs::path>> goldens;
  for (auto& scene : scenes) {
    const fs::path folder = golden_root / scene.name;
    goldens.push_back(goldenFiles(folder, scene));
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
  const RunInfo run_info = collectRunInfo(&device);
  bool all_pass = true;
  size_t approved = 0, removed = 0;
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  Columns columns;
  for (size_t s = 0; s < scenes.size(); ++s) {
    columns.scene = std::max(columns.scene, int(scenes[s].name.size()));
    for (const auto& mode : scenes[s].filters) columns.mode = std::max(columns.mode, int(mode.name.size()));
    for (const auto& golden : goldens[s]) columns.mode = std::max(columns.mode, int(golden.first.size()));
  }
  std::cout << header(columns) << "\n";
  for (size_t s = 0; s < scenes.size(); ++s) {
    const SceneDesc& scene = scenes[s];
    const GoldenTolerance& tolerance = tolerances[s];
    const fs::path folder = golden_root / scene.name;
    std::vector<FilterMode> modes = scene.filters;
    SceneRenderer renderer(device, shaders, scene, modes);
    std::set<std::string> rendered;
    for (const auto& mode : modes) {
      rendered.insert(mode.name);
      RenderedImage image = renderer.render(mode);
      std::vector<uint8_t> actual = encodeSrgb8(image.rgba);
      const fs::path base = fs::path(args.output_dir) / (scene.name + "-" + mode.name);
      const ImageTags tags{scene.name, mode.name, run_info.device};
      if (!args.update) removeEarlierFailure(base);
      if (args.write_actual) writePngRgba8(base.string() + ".png", image.width, image.height, actual, tags);
      if (args.update) {
        ensureWritableDirectory(folder);
        writePngRgba8(folder / (mode.name + ".png"), image.width, image.height, actual,
                      {scene.name, mode.name, "", /*reproducible=*/true});
        ++approved;
        continue;
      }
      auto golden_file = goldens[s].find(mode.name);
      if (golden_file == goldens[s].end()) {
        all_pass = false;
        writePngRgba8(base.string() + kActualSuffix, image.width, image.height, actual, tags);
        std::cout << row(columns, scene.name, mode.name, {}, "NO GOLDEN") << "\n";
        const std::string message = "no golden image " + (folder / (mode.name + ".png")).string() + "; the image is " +
                                    base.string() + kActualSuffix + " (run with --update to approve it)";
        std::cerr << "texfilter: check: " << scene.name << ": " << mode.name << ": " << message << "\n";
        writeFailureRecord(base,
                           {{"scene", scene.name}, {"scene_file", scene.file.string()}, {"mode", mode.name},
                            {"kind", "no_golden"}, {"message", message},
                            {"images", {{"actual", fileName(base, kActualSuffix)}}}},
                           run_info);
        continue;
      }
      Png8 golden = readPng8(golden_file->second);
      GoldenComparison c = compareWithGolden(actual, image.width, image.height, golden, tolerance);
      results.push_back({{"scene", scene.name},
                        {"mode", mode.name},
                        {"golden", golden_file->second.string()},
                        {"max_difference", c.max_difference},
                        {"beyond", c.beyond},
                        {"pixels", c.pixels},
                        {"fraction", c.fraction},
                        {"max_channel_difference", tolerance.max_channel_difference},
                        {"max_fraction_beyond", tolerance.max_fraction_beyond},
                        {"pass", c.pass}});
      std::cout << row(columns, scene.name, mode.name, c, c.pass ? "pass" : "FAIL") << "\n";
      if (c.pass) continue;
      all_pass = false;
      writePngRgba8(base.string() + kActualSuffix, image.width, image.height, actual, tags);
      writePngRgba8(base.string() + kExpectedSuffix, golden.width, golden.height, golden.rgba,
                    {scene.name, mode.name, "golden " + golden_file->second.string()});
      nlohmann::ordered_json record{{"scene", scene.name}, {"scene_file", scene.file.string()}, {"mode", mode.name},
                                    {"golden", golden_file->second.string()}};
      if (!c.size_matches) {
        const std::string message = "rendered " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                    " but the golden " + golden_file->second.string() + " is " +
                                    std::to_string(golden.width) + "x" + std::to_string(golden.height) +
                                    "; the image is " + base.string() + kActualSuffix;
        std::cerr << "texfilter: check: " << scene.name << ": " << mode.name << ": " << message << "\n";
        record["kind"] = "size_mismatch";
        record["message"] = message;
        record["images"] = {{"expected", fileName(base, kExpectedSuffix)}, {"actual", fileName(base, kActualSuffix)}};
        writeFailureRecord(base, record, run_info);
        continue;
      }
      const GoldenFailureDetail detail = analyseGoldenFailure(actual, golden, tolerance);
      writeSideBySide(base.string() + kSideBySideSuffix, actual, golden, detail, tolerance, tags);
      char numbers[256];
      std::snprintf(numbers, sizeof(numbers), "%llu of %llu pixels (%.4f%%) differ by more than %d/255 (max %d/255); "
                    "at most %.4f%% may", static_cast<unsigned long long>(c.beyond),
                    static_cast<unsigned long long>(c.pixels), 100.0 * c.fraction, tolerance.max_channel_difference,
                    c.max_difference, 100.0 * tolerance.max_fraction_beyond);
      const std::string worst = worstPixelLine(detail.worst);
      std::cerr << "texfilter: check: " << scene.name << " (" << scene.file.string() << "): " << mode.name << ": "
                << numbers << "; see " << base.string() << kSideBySideSuffix << " (expected | actual | difference)\n"
                << "texfilter: check: " << scene.name << ": " << mode.name << ": " << worst << "\n";
      record["kind"] = "beyond_tolerance";
      record["message"] = numbers;
      record["worst_pixel_line"] = worst;
      record["max_difference"] = c.max_difference;
      record["beyond"] = c.beyond;
      record["pixels"] = c.pixels;
      record["fraction"] = c.fraction;
      record["max_channel_difference"] = tolerance.max_channel_difference;
      record["max_fraction_beyond"] = tolerance.max_fraction_beyond;
      record["bounding_box"] = detail.any_beyond ? nlohmann::ordered_json{{"x0", detail.x0}, {"y0", detail.y0},
                                                                          {"x1", detail.x1}, {"y1", detail.y1}}
                                                 : nlohmann::ordered_json(nullptr);
      record["images"] = {{"side_by_side", fileName(base, kSideBySideSuffix)},
                          {"expected", fileName(base, kExpectedSuffix)},
                          {"actual", fileName(base, kActualSuffix)}};
      writeFailureRecord(base, record, run_info);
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
      std::cout << row(columns, scene.name, mode, {}, "STALE") << "\n";
      const std::string message =
          file.string() + " is the golden of a mode the scene does not list (run with --update to remove it)";
      std::cerr << "texfilter: check: " << scene.name << ": " << message << "\n";
      writeFailureRecord(fs::path(args.output_dir) / (scene.name + "-" + mode),
                         {{"scene", scene.name}, {"scene_file", scene.file.string()}, {"mode", mode},
                          {"kind", "stale_golden"}, {"message", message}},
                         run_info);
    }
    if (args.update && !fs::exists(folder / kToleranceFile))
      writeTextAtomically(folder / kToleranceFile, toleranceJson(tolerance));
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
      "0.001). On a failure OUTPUT/<scene>-<mode>-side-by-side.png shows expected | actual | difference (pixels beyond the "
      "tolerance boxed), the expected and actual images are written beside it, and OUTPUT/index.html lists every "
      "failure in the folder; exit 1");
  cmd->add_option("scenes", args->scenes, "Scene files (JSON, see scenes/README.md)")->required();
  cmd->add_option("--golden", args->golden_dir, "Folder of the golden images, one subfolder per scene")->required();
  cmd->add_flag("--update", args->update,
                "Approve: write the current images as the goldens (and a default tolerance.json where none is), "
                "remove goldens of modes a scene no longer lists");
  cmd->add_option("-o,--output", args->output_dir, "Folder for the failures' pictures and index.html")->capture_default_str();
  cmd->add_option("--size", args->size,
                  "Render at WxH (default: the size of the scene's goldens; with --update and no goldens yet, the "
                  "scene's own)");
  cmd->add_flag("--write-actual", args->write_actual,
                "Also write every rendered image, passing or not, as OUTPUT/<scene>-<mode>.png");
  cmd->add_option("--json", args->json, "Also write every comparison's numbers as JSON to this file");
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
