// The golden-image workflow behind `texfilter check`: a scene's approved images
// GOLDEN/<scene>/<mode>.png and its tolerance.json, the typed verdict on a rendered image against
// them, the files a failure leaves in the output folder (actual, expected, side by side and the
// failure record the index page is built from), goldens of modes a scene no longer lists, and
// approval (--update). The command (cli/check_command.cpp) handles arguments and prints.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/golden.h"
#include "eval/image_metrics.h"
#include "eval/image_writer.h"
#include "eval/run_info.h"
#include "scene/scene.h"

namespace tf {

inline constexpr const char* kToleranceFile = "tolerance.json";

// The files check writes for a failing image, by suffix after OUTPUT/<scene>-<mode>.
inline constexpr const char* kActualSuffix = "-actual.png";
inline constexpr const char* kExpectedSuffix = "-expected.png";
inline constexpr const char* kSideBySideSuffix = "-side-by-side.png";

enum class GoldenVerdict {
  Pass,          // within the mode's tolerance, nothing to warn about
  Warn,          // within its fail bounds, beyond its warn bounds (or NaN/Inf in the render)
  Fail,          // beyond its fail bounds
  SizeMismatch,  // the rendered image and the golden differ in size
  NoGolden,      // the scene lists the mode, no golden is approved for it
  Stale,         // a golden of a mode the scene no longer lists
  Error,         // the mode could not be rendered
};

// --json's, the failure record's and JUnit's word: "pass", "warn", "fail", "size_mismatch",
// "no_golden", "stale_golden", "error".
const char* goldenVerdictName(GoldenVerdict verdict);
// The table's result column: "pass", "WARN", "FAIL", "SIZE MISMATCH", "NO GOLDEN", "STALE", "ERROR".
const char* goldenVerdictLabel(GoldenVerdict verdict);
// Every verdict but Pass and Warn fails the run (exit 1).
bool goldenVerdictFails(GoldenVerdict verdict);

// One scene's approved images.
struct GoldenSet {
  std::filesystem::path folder;                        // GOLDEN/<scene name>
  std::map<std::string, std::filesystem::path> files;  // mode name -> folder/<mode>.png
  ToleranceFile tolerance;                             // folder/tolerance.json, or the defaults
};

// A golden is <mode>.png for a mode's canonical name (a built-in mode or one the scene declares):
// any other file in the folder is not ours, so it is neither compared, nor reported stale, nor
// removed by --update.
bool isGoldenName(const std::filesystem::path& file, const SceneDesc& scene);

// A mistyped --golden is bad input, not a "NO GOLDEN" row per image. Both throw InputError naming
// `given` (the option's value): when `root` exists and is not a folder, and (checking, not
// approving, which creates them) unless `root` is a folder holding a folder of one of the scenes.
void checkGoldenRootNotAFile(const std::filesystem::path& root, const std::string& given);
void checkGoldenRootHoldsScenes(const std::filesystem::path& root, const std::string& given,
                                const std::vector<SceneDesc>& scenes);

// Lists root/<scene name> and reads its tolerance (whose "modes" must name the scene's modes or
// goldens); throws InputError on an unreadable folder or a bad tolerance.json.
GoldenSet loadGoldenSet(const std::filesystem::path& root, const SceneDesc& scene);

// The size every golden of a scene has (they must agree, else InputError); none when there are none.
std::optional<std::pair<uint32_t, uint32_t>> goldenSize(const GoldenSet& set);

// A rendered image, 8-bit sRGB RGBA as its PNG is written.
struct ActualImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// A rendered image judged against its golden.
struct GoldenJudgement {
  GoldenVerdict verdict = GoldenVerdict::NoGolden;
  GoldenComparison comparison;   // zeros for NoGolden
  GoldenTolerance tolerance;     // the mode's bounds
  std::filesystem::path golden;  // the golden compared with; NoGolden: where it would be
  Png8 golden_image;             // empty for NoGolden
};

// Pass, Warn, Fail or SizeMismatch from the comparison (NaN/Inf in the render warns), NoGolden.
GoldenJudgement judgeAgainstGolden(const GoldenSet& set, const std::string& mode, const ActualImage& actual,
                                   const RangeCounts& range = {});

// Why a Warn warns (its numbers, and NaN/Inf in the render); empty otherwise.
std::string goldenWarning(const GoldenJudgement& judgement, const RangeCounts& range);

// One row of a check run: what the table, --json, --junit and the index page show.
struct CheckResult {
  std::string scene, scene_file, mode;
  GoldenVerdict verdict = GoldenVerdict::Error;
  std::optional<GoldenComparison> comparison;               // where an image was compared with a golden
  std::optional<GoldenTolerance> tolerance;                 // the mode's bounds, where it has a golden
  std::optional<RangeCounts> range;                         // where the mode was rendered
  std::filesystem::path golden;                             // where the golden is or would be
  std::string message;                                      // why it warns or fails
  std::string worst_pixel;                                  // idiff's line, for a Fail
  std::vector<std::pair<std::string, std::string>> images;  // label -> file name in the output folder
  double seconds = 0;                                       // rendering and judging it
};

// --json's row: every key always present, null where a number does not exist.
nlohmann::ordered_json checkResultJson(const CheckResult& result);

// For a judgement other than Pass and Warn: writes base-actual.png, and with a golden
// base-expected.png, for Fail base-side-by-side.png, then base-failure.json; `base` is
// OUTPUT/<scene>-<mode>. Fills the result's message, worst pixel and images.
void writeGoldenFailure(const GoldenJudgement& judgement, const SceneDesc& scene, const std::filesystem::path& base,
                        const ActualImage& actual, const ImageTags& tags, const RunInfo& run, CheckResult& result);

// The goldens of `set` whose modes are not in `rendered`: mode name -> file.
std::map<std::string, std::filesystem::path> staleGoldens(const GoldenSet& set, const std::set<std::string>& rendered);

// Writes base-failure.json for a stale golden; fills the result's message.
void writeStaleGoldenRecord(const SceneDesc& scene, const std::filesystem::path& file,
                            const std::filesystem::path& base, const RunInfo& run, CheckResult& result);

// The output folder describes one run: OUTPUT/check-run.json is that run's report (--json's
// content, plus "files", every file the run wrote there). A new run first removes the files the
// last one listed, and failure records any run left, and nothing else.
inline constexpr const char* kCheckRunFile = "check-run.json";
void clearPreviousCheckRun(const std::filesystem::path& output);

// --update writes only inside the golden folder: `file` (a golden or tolerance.json of `set`),
// with symbolic links followed, must lie inside set.folder's parent (GOLDEN). A committed link to
// a picture elsewhere is not replaced by a render: InputError naming the link and its target.
void checkApprovalTarget(const GoldenSet& set, const std::filesystem::path& file);

// Held by --update while it approves: two at once on one GOLDEN would both say "approved" and
// leave goldens matching neither. An flock on the folder itself (no lock file among the goldens),
// released when the process ends, however it ends. InputError when another process holds it.
class GoldenFolderLock {
 public:
  explicit GoldenFolderLock(const std::filesystem::path& root);
  ~GoldenFolderLock();
  GoldenFolderLock(const GoldenFolderLock&) = delete;
  GoldenFolderLock& operator=(const GoldenFolderLock&) = delete;

 private:
  int fd_ = -1;
};

// --update: the image becomes set.folder/<mode>.png (reproducible tags); a stale golden is removed
// (InputError when it cannot be); a folder without tolerance.json gets the defaults.
void approveGolden(const GoldenSet& set, const std::string& scene, const std::string& mode, const ActualImage& actual);
void removeStaleGolden(const std::filesystem::path& file);
void writeToleranceIfMissing(const GoldenSet& set);

}  // namespace tf
