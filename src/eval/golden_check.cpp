// The golden workflow: finding a scene's goldens, judging an image against them, and the files a
// failure, a stale golden or an approval writes.
#include "eval/golden_check.h"

#include <cstdio>

#include "core/errors.h"
#include "eval/failure_index.h"
#include "eval/golden_failure.h"
#include "scene/filter_registry.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

std::string fileName(const fs::path& base, const char* suffix) { return base.filename().string() + suffix; }

// OUTPUT/<scene>-<mode>-failure.json, which the index page is built from.
void writeFailureRecord(const fs::path& base, nlohmann::ordered_json record, const RunInfo& run) {
  record["format_version"] = kReportFormatVersion;
  record["run"] = runInfoJson(run);
  writeTextAtomically(base.string() + kFailureRecordSuffix, record.dump(2) + "\n");
}

}  // namespace

const char* goldenVerdictLabel(GoldenVerdict verdict) {
  switch (verdict) {
    case GoldenVerdict::Pass: return "pass";
    case GoldenVerdict::BeyondTolerance: return "FAIL";
    case GoldenVerdict::SizeMismatch: return "FAIL";
    case GoldenVerdict::NoGolden: return "NO GOLDEN";
    case GoldenVerdict::Stale: return "STALE";
  }
  return "FAIL";
}

const char* goldenFailureKind(GoldenVerdict verdict) {
  switch (verdict) {
    case GoldenVerdict::Pass: return "pass";
    case GoldenVerdict::BeyondTolerance: return "beyond_tolerance";
    case GoldenVerdict::SizeMismatch: return "size_mismatch";
    case GoldenVerdict::NoGolden: return "no_golden";
    case GoldenVerdict::Stale: return "stale_golden";
  }
  return "beyond_tolerance";
}

bool isGoldenName(const fs::path& file, const SceneDesc& scene) {
  if (file.extension() != ".png") return false;
  auto mode = parseFilterMode(file.stem().string(), scene.declared_filter_modes);
  return mode && mode->name == file.stem().string();
}

void checkGoldenRootNotAFile(const fs::path& root, const std::string& given) {
  std::error_code golden_ec;
  if (fs::exists(root, golden_ec) && !fs::is_directory(root, golden_ec))
    throw InputError(given + ": --golden: not a folder (goldens are kept as DIR/<scene>/<mode>.png)");
}

void checkGoldenRootHoldsScenes(const fs::path& root, const std::string& given, const std::vector<SceneDesc>& scenes) {
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw InputError(given + ": --golden: " + (fs::exists(root, ec) ? "not a folder" : "no such folder") +
                     " (expected DIR/<scene>/<mode>.png; --update creates it)");
  bool any = false;
  for (const auto& scene : scenes) any = any || fs::is_directory(root / scene.name, ec);
  if (!any)
    throw InputError(given + ": --golden: holds no folder for " +
                     (scenes.size() == 1 ? "the scene '" + scenes[0].name + "'"
                                         : "any of the " + std::to_string(scenes.size()) + " scenes") +
                     " (expected DIR/<scene>/<mode>.png; --update approves new goldens)");
}

GoldenSet loadGoldenSet(const fs::path& root, const SceneDesc& scene) {
  GoldenSet set;
  set.folder = root / scene.name;
  std::error_code ec;
  if (fs::is_directory(set.folder, ec)) {
    for (const auto& entry : fs::directory_iterator(set.folder, ec))
      if (entry.is_regular_file() && isGoldenName(entry.path(), scene))
        set.files[entry.path().stem().string()] = entry.path();
    if (ec) throw InputError(set.folder.string() + ": cannot list the golden images: " + ec.message());
  }
  std::error_code tolerance_ec;
  if (fs::exists(set.folder / kToleranceFile, tolerance_ec)) set.tolerance = loadTolerance(set.folder / kToleranceFile);
  return set;
}

std::optional<std::pair<uint32_t, uint32_t>> goldenSize(const GoldenSet& set) {
  std::optional<std::pair<uint32_t, uint32_t>> size;
  fs::path first;
  for (const auto& [mode, file] : set.files) {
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

GoldenJudgement judgeAgainstGolden(const GoldenSet& set, const std::string& mode, const ActualImage& actual) {
  GoldenJudgement judgement;
  auto file = set.files.find(mode);
  if (file == set.files.end()) {
    judgement.verdict = GoldenVerdict::NoGolden;
    judgement.golden = set.folder / (mode + ".png");
    return judgement;
  }
  judgement.golden = file->second;
  judgement.golden_image = readPng8(file->second);
  judgement.comparison =
      compareWithGolden(actual.rgba, actual.width, actual.height, judgement.golden_image, set.tolerance);
  judgement.verdict = judgement.comparison.pass            ? GoldenVerdict::Pass
                      : !judgement.comparison.size_matches ? GoldenVerdict::SizeMismatch
                                                           : GoldenVerdict::BeyondTolerance;
  return judgement;
}

nlohmann::ordered_json goldenResultJson(const std::string& scene, const std::string& mode,
                                        const GoldenJudgement& judgement, const GoldenTolerance& tolerance) {
  const GoldenComparison& c = judgement.comparison;
  return {{"scene", scene},
          {"mode", mode},
          {"golden", judgement.golden.string()},
          {"max_difference", c.max_difference},
          {"beyond", c.beyond},
          {"pixels", c.pixels},
          {"fraction", c.fraction},
          {"max_channel_difference", tolerance.max_channel_difference},
          {"max_fraction_beyond", tolerance.max_fraction_beyond},
          {"pass", c.pass}};
}

void removeEarlierFailure(const fs::path& base) {
  for (const char* suffix : {kActualSuffix, kExpectedSuffix, kSideBySideSuffix, kFailureRecordSuffix}) {
    std::error_code ec;
    fs::remove(base.string() + suffix, ec);
  }
}

GoldenFailureNote writeGoldenFailure(const GoldenJudgement& judgement, const SceneDesc& scene, const std::string& mode,
                                     const fs::path& base, const ActualImage& actual, const GoldenTolerance& tolerance,
                                     const ImageTags& tags, const RunInfo& run) {
  GoldenFailureNote note;
  writePngRgba8(base.string() + kActualSuffix, actual.width, actual.height, actual.rgba, tags);
  if (judgement.verdict == GoldenVerdict::NoGolden) {
    note.message = "no golden image " + judgement.golden.string() + "; the image is " + base.string() + kActualSuffix +
                   " (run with --update to approve it)";
    writeFailureRecord(base,
                       {{"scene", scene.name},
                        {"scene_file", scene.file.string()},
                        {"mode", mode},
                        {"kind", goldenFailureKind(judgement.verdict)},
                        {"message", note.message},
                        {"images", {{"actual", fileName(base, kActualSuffix)}}}},
                       run);
    return note;
  }
  const Png8& golden = judgement.golden_image;
  const GoldenComparison& c = judgement.comparison;
  writePngRgba8(base.string() + kExpectedSuffix, golden.width, golden.height, golden.rgba,
                {scene.name, mode, "golden " + judgement.golden.string()});
  nlohmann::ordered_json record{{"scene", scene.name},
                                {"scene_file", scene.file.string()},
                                {"mode", mode},
                                {"golden", judgement.golden.string()}};
  record["kind"] = goldenFailureKind(judgement.verdict);
  if (judgement.verdict == GoldenVerdict::SizeMismatch) {
    note.message = "rendered " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                   " but the golden " + judgement.golden.string() + " is " + std::to_string(golden.width) + "x" +
                   std::to_string(golden.height) + "; the image is " + base.string() + kActualSuffix;
    record["message"] = note.message;
    record["images"] = {{"expected", fileName(base, kExpectedSuffix)}, {"actual", fileName(base, kActualSuffix)}};
    writeFailureRecord(base, record, run);
    return note;
  }
  const GoldenFailureDetail detail = analyseGoldenFailure(actual.rgba, golden, tolerance);
  writeSideBySide(base.string() + kSideBySideSuffix, actual.rgba, golden, detail, tolerance, tags);
  char numbers[256];
  std::snprintf(numbers, sizeof(numbers),
                "%llu of %llu pixels (%.4f%%) differ by more than %d/255 (max %d/255); at most %.4f%% may",
                static_cast<unsigned long long>(c.beyond), static_cast<unsigned long long>(c.pixels),
                100.0 * c.fraction, tolerance.max_channel_difference, c.max_difference,
                100.0 * tolerance.max_fraction_beyond);
  note.message = numbers;
  note.worst_pixel = worstPixelLine(detail.worst);
  record["message"] = note.message;
  record["worst_pixel_line"] = note.worst_pixel;
  record["max_difference"] = c.max_difference;
  record["beyond"] = c.beyond;
  record["pixels"] = c.pixels;
  record["fraction"] = c.fraction;
  record["max_channel_difference"] = tolerance.max_channel_difference;
  record["max_fraction_beyond"] = tolerance.max_fraction_beyond;
  record["bounding_box"] =
      detail.any_beyond
          ? nlohmann::ordered_json{{"x0", detail.x0}, {"y0", detail.y0}, {"x1", detail.x1}, {"y1", detail.y1}}
          : nlohmann::ordered_json(nullptr);
  record["images"] = {{"side_by_side", fileName(base, kSideBySideSuffix)},
                      {"expected", fileName(base, kExpectedSuffix)},
                      {"actual", fileName(base, kActualSuffix)}};
  writeFailureRecord(base, record, run);
  return note;
}

std::map<std::string, fs::path> staleGoldens(const GoldenSet& set, const std::set<std::string>& rendered) {
  std::map<std::string, fs::path> stale;
  for (const auto& [mode, file] : set.files)
    if (!rendered.count(mode)) stale[mode] = file;
  return stale;
}

std::string writeStaleGoldenRecord(const SceneDesc& scene, const std::string& mode, const fs::path& file,
                                   const fs::path& base, const RunInfo& run) {
  const std::string message =
      file.string() + " is the golden of a mode the scene does not list (run with --update to remove it)";
  writeFailureRecord(base,
                     {{"scene", scene.name},
                      {"scene_file", scene.file.string()},
                      {"mode", mode},
                      {"kind", goldenFailureKind(GoldenVerdict::Stale)},
                      {"message", message}},
                     run);
  return message;
}

void approveGolden(const GoldenSet& set, const std::string& scene, const std::string& mode, const ActualImage& actual) {
  ensureWritableDirectory(set.folder);
  writePngRgba8(set.folder / (mode + ".png"), actual.width, actual.height, actual.rgba,
                {scene, mode, "", /*reproducible=*/true});
}

void removeStaleGolden(const fs::path& file) {
  std::error_code ec;
  fs::remove(file, ec);
  if (ec) throw InputError(file.string() + ": cannot remove the stale golden: " + ec.message());
}

void writeToleranceIfMissing(const GoldenSet& set) {
  if (!fs::exists(set.folder / kToleranceFile))
    writeTextAtomically(set.folder / kToleranceFile, toleranceJson(set.tolerance));
}

}  // namespace tf
