// The golden workflow: finding a scene's goldens, judging an image against them, and the files a
// failure, a stale golden or an approval writes.
#include "eval/golden_check.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/errors.h"
#include "core/folder_path.h"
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

const char* goldenVerdictName(GoldenVerdict verdict) {
  switch (verdict) {
    case GoldenVerdict::Pass: return "pass";
    case GoldenVerdict::Warn: return "warn";
    case GoldenVerdict::Fail: return "fail";
    case GoldenVerdict::SizeMismatch: return "size_mismatch";
    case GoldenVerdict::NoGolden: return "no_golden";
    case GoldenVerdict::Stale: return "stale_golden";
    case GoldenVerdict::Error: return "error";
  }
  return "error";
}

const char* goldenVerdictLabel(GoldenVerdict verdict) {
  switch (verdict) {
    case GoldenVerdict::Pass: return "pass";
    case GoldenVerdict::Warn: return "WARN";
    case GoldenVerdict::Fail: return "FAIL";
    case GoldenVerdict::SizeMismatch: return "SIZE MISMATCH";
    case GoldenVerdict::NoGolden: return "NO GOLDEN";
    case GoldenVerdict::Stale: return "STALE";
    case GoldenVerdict::Error: return "ERROR";
  }
  return "ERROR";
}

bool goldenVerdictFails(GoldenVerdict verdict) {
  return verdict != GoldenVerdict::Pass && verdict != GoldenVerdict::Warn;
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
  std::vector<std::string> known;
  for (const auto& mode : scene.filters) known.push_back(mode.name);
  for (const auto& [mode, file] : set.files)
    if (std::find(known.begin(), known.end(), mode) == known.end()) known.push_back(mode);
  std::error_code tolerance_ec;
  if (fs::exists(set.folder / kToleranceFile, tolerance_ec))
    set.tolerance = loadTolerance(set.folder / kToleranceFile, &known);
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

GoldenJudgement judgeAgainstGolden(const GoldenSet& set, const std::string& mode, const ActualImage& actual,
                                   const RangeCounts& range) {
  GoldenJudgement judgement;
  judgement.tolerance = set.tolerance.forMode(mode);
  auto file = set.files.find(mode);
  if (file == set.files.end()) {
    judgement.verdict = GoldenVerdict::NoGolden;
    judgement.golden = set.folder / (mode + ".png");
    return judgement;
  }
  judgement.golden = file->second;
  judgement.golden_image = readPng8(file->second);
  const GoldenComparison& c = judgement.comparison =
      compareWithGolden(actual.rgba, actual.width, actual.height, judgement.golden_image, judgement.tolerance);
  judgement.verdict = !c.size_matches                  ? GoldenVerdict::SizeMismatch
                      : !c.pass                        ? GoldenVerdict::Fail
                      : c.warn || range.non_finite > 0 ? GoldenVerdict::Warn
                                                       : GoldenVerdict::Pass;
  return judgement;
}

std::string goldenWarning(const GoldenJudgement& judgement, const RangeCounts& range) {
  std::string text;
  const GoldenComparison& c = judgement.comparison;
  char line[256];
  if (c.warn) {
    std::snprintf(
        line, sizeof(line),
        "%llu of %llu pixels (%.4f%%) differ by more than %d/255 (max %d/255), at most %.4f%% without a warning",
        static_cast<unsigned long long>(c.warn_beyond), static_cast<unsigned long long>(c.pixels),
        c.pixels ? 100.0 * double(c.warn_beyond) / double(c.pixels) : 0.0, judgement.tolerance.warn_channel_difference,
        c.max_difference, 100.0 * judgement.tolerance.warn_fraction_beyond);
    text = line;
  }
  if (range.non_finite) {
    std::snprintf(line, sizeof(line), "%s%llu pixel(s) of the render are NaN or Inf (the PNG shows them as 0)",
                  text.empty() ? "" : "; ", static_cast<unsigned long long>(range.non_finite));
    text += line;
  }
  return text;
}

namespace {

nlohmann::ordered_json orNull(bool present, nlohmann::ordered_json value) {
  return present ? value : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json checkResultJson(const CheckResult& r) {
  const bool compared = r.comparison && r.comparison->size_matches;
  const GoldenComparison c = r.comparison.value_or(GoldenComparison{});
  nlohmann::ordered_json images = nlohmann::ordered_json::object();
  for (const auto& [label, file] : r.images) images[label] = file;
  nlohmann::ordered_json fails = nullptr;
  if (compared) fails = {{"fraction", c.fraction_fails}, {"block", c.block_fails}, {"hard", c.hard_fails}};
  nlohmann::ordered_json block = nullptr;
  if (compared && c.block_fails) block = {{"x", c.block_x}, {"y", c.block_y}, {"size", r.tolerance->fail_block}};
  return {{"scene", r.scene},
          {"mode", r.mode},
          {"verdict", goldenVerdictName(r.verdict)},
          {"pass", !goldenVerdictFails(r.verdict)},
          {"message", orNull(!r.message.empty(), r.message)},
          {"golden", orNull(!r.golden.empty(), r.golden.string())},
          {"max_difference", orNull(compared, c.max_difference)},
          {"beyond", orNull(compared, c.beyond)},
          {"pixels", orNull(compared, c.pixels)},
          {"fraction", orNull(compared, c.fraction)},
          {"hard_beyond", orNull(compared, c.hard_beyond)},
          {"blocks", orNull(compared, c.blocks)},
          {"first_block", block},
          {"warn_beyond", orNull(compared, c.warn_beyond)},
          {"fails", fails},
          {"worst_pixel", orNull(!r.worst_pixel.empty(), r.worst_pixel)},
          {"out_of_range_pixels", orNull(bool(r.range), r.range ? r.range->out_of_range : 0)},
          {"non_finite_pixels", orNull(bool(r.range), r.range ? r.range->non_finite : 0)},
          {"tolerance", r.tolerance ? toleranceObject(*r.tolerance) : nlohmann::ordered_json(nullptr)},
          {"images", images},
          {"seconds", r.seconds}};
}

void writeGoldenFailure(const GoldenJudgement& judgement, const SceneDesc& scene, const fs::path& base,
                        const ActualImage& actual, const ImageTags& tags, const RunInfo& run, CheckResult& result) {
  writePngRgba8(base.string() + kActualSuffix, actual.width, actual.height, actual.rgba, tags);
  nlohmann::ordered_json record{{"scene", scene.name},
                                {"scene_file", scene.file.string()},
                                {"mode", result.mode},
                                {"golden", judgement.golden.string()},
                                {"kind", goldenVerdictName(judgement.verdict)}};
  if (judgement.verdict == GoldenVerdict::NoGolden) {
    result.message = "no golden image " + judgement.golden.string() + "; the image is " + base.string() +
                     kActualSuffix + " (run with --update to approve it)";
    result.images = {{"actual", fileName(base, kActualSuffix)}};
  } else if (judgement.verdict == GoldenVerdict::SizeMismatch) {
    const Png8& golden = judgement.golden_image;
    writePngRgba8(base.string() + kExpectedSuffix, golden.width, golden.height, golden.rgba,
                  {scene.name, result.mode, "golden " + judgement.golden.string()});
    result.message = "rendered " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                     " but the golden " + judgement.golden.string() + " is " + std::to_string(golden.width) + "x" +
                     std::to_string(golden.height) + "; the image is " + base.string() + kActualSuffix;
    result.images = {{"expected", fileName(base, kExpectedSuffix)}, {"actual", fileName(base, kActualSuffix)}};
  } else {
    const Png8& golden = judgement.golden_image;
    const GoldenComparison& c = judgement.comparison;
    writePngRgba8(base.string() + kExpectedSuffix, golden.width, golden.height, golden.rgba,
                  {scene.name, result.mode, "golden " + judgement.golden.string()});
    const GoldenFailureDetail detail = analyseGoldenFailure(actual.rgba, golden, judgement.tolerance);
    writeSideBySide(base.string() + kSideBySideSuffix, actual.rgba, golden, detail, judgement.tolerance, tags);
    result.message = goldenFailureReasons(c, judgement.tolerance);
    result.worst_pixel = worstPixelLine(detail.worst);
    record["worst_pixel_line"] = result.worst_pixel;
    record["max_difference"] = c.max_difference;
    record["beyond"] = c.beyond;
    record["pixels"] = c.pixels;
    record["fraction"] = c.fraction;
    record["tolerance"] = toleranceObject(judgement.tolerance);
    record["bounding_box"] =
        detail.any_beyond
            ? nlohmann::ordered_json{{"x0", detail.x0}, {"y0", detail.y0}, {"x1", detail.x1}, {"y1", detail.y1}}
            : nlohmann::ordered_json(nullptr);
    result.images = {{"side_by_side", fileName(base, kSideBySideSuffix)},
                     {"expected", fileName(base, kExpectedSuffix)},
                     {"actual", fileName(base, kActualSuffix)}};
  }
  record["message"] = result.message;
  nlohmann::ordered_json images = nlohmann::ordered_json::object();
  for (const auto& [label, file] : result.images) images[label] = file;
  record["images"] = images;
  writeFailureRecord(base, record, run);
  result.images.emplace_back("record", fileName(base, kFailureRecordSuffix));
}

std::map<std::string, fs::path> staleGoldens(const GoldenSet& set, const std::set<std::string>& rendered) {
  std::map<std::string, fs::path> stale;
  for (const auto& [mode, file] : set.files)
    if (!rendered.count(mode)) stale[mode] = file;
  return stale;
}

void writeStaleGoldenRecord(const SceneDesc& scene, const fs::path& file, const fs::path& base, const RunInfo& run,
                            CheckResult& result) {
  result.message = file.string() + " is the golden of a mode the scene does not list (run with --update to remove it)";
  writeFailureRecord(base,
                     {{"scene", scene.name},
                      {"scene_file", scene.file.string()},
                      {"mode", result.mode},
                      {"golden", file.string()},
                      {"kind", goldenVerdictName(GoldenVerdict::Stale)},
                      {"message", result.message}},
                     run);
  result.images = {{"record", fileName(base, kFailureRecordSuffix)}};
}

void clearPreviousCheckRun(const fs::path& output) {
  std::error_code ec;
  std::vector<fs::path> doomed;
  // Only plain names inside the folder: a hand-edited list cannot reach outside it.
  try {
    std::ifstream in(output / kCheckRunFile);
    if (in) {
      const nlohmann::json previous = nlohmann::json::parse(in);
      for (const auto& name : previous.value("files", nlohmann::json::array()))
        if (name.is_string()) {
          const fs::path file(name.get<std::string>());
          if (file == file.filename() && file != "." && file != "..") doomed.push_back(output / file);
        }
    }
  } catch (const nlohmann::json::exception&) {
    // An unreadable list names nothing; the records below are still found by name.
  }
  for (const auto& entry : fs::directory_iterator(output, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name != kFailureRecordSuffix && name.ends_with(kFailureRecordSuffix))
      doomed.push_back(entry.path());
  }
  doomed.push_back(output / kCheckRunFile);
  for (const auto& file : doomed)
    if (fs::is_regular_file(fs::symlink_status(file, ec))) fs::remove(file, ec);
}

void checkApprovalTarget(const GoldenSet& set, const fs::path& file) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(set.folder.parent_path(), ec);
  const fs::path real = fs::weakly_canonical(file, ec);
  if (ec || !isInsideFolder(real, root))
    throw InputError(file.string() + ": leads to " + real.string() + " (a symbolic link), outside the golden folder " +
                     set.folder.parent_path().string() + "; --update writes goldens inside it only");
}

GoldenFolderLock::GoldenFolderLock(const fs::path& root) {
  fd_ = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw InputError(root.string() + ": cannot open the golden folder: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw InputError(root.string() +
                       ": another texfilter check --update is approving goldens in this folder; "
                       "run one at a time");
    throw InputError(root.string() + ": cannot lock the golden folder: " + std::strerror(error));
  }
}

GoldenFolderLock::~GoldenFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void approveGolden(const GoldenSet& set, const std::string& scene, const std::string& mode, const ActualImage& actual) {
  ensureWritableDirectory(set.folder);
  checkApprovalTarget(set, set.folder / (mode + ".png"));
  writePngRgba8(set.folder / (mode + ".png"), actual.width, actual.height, actual.rgba,
                {scene, mode, "", /*reproducible=*/true});
}

void removeStaleGolden(const fs::path& file) {
  std::error_code ec;
  fs::remove(file, ec);
  if (ec) throw InputError(file.string() + ": cannot remove the stale golden: " + ec.message());
}

void writeToleranceIfMissing(const GoldenSet& set) {
  if (!fs::exists(set.folder / kToleranceFile)) {
    checkApprovalTarget(set, set.folder / kToleranceFile);
    writeTextAtomically(set.folder / kToleranceFile, toleranceJson(set.tolerance.scene));
  }
}

}  // namespace tf
