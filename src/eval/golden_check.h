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
  Pass,             // within the scene's tolerance
  BeyondTolerance,  // too many pixels differ by more than it allows
  SizeMismatch,     // the rendered image and the golden differ in size
  NoGolden,         // the scene lists the mode, no golden is approved for it
  Stale,            // a golden of a mode the scene no longer lists
};

// The table's result column: "pass", "FAIL", "FAIL", "NO GOLDEN", "STALE".
const char* goldenVerdictLabel(GoldenVerdict verdict);
// The failure record's "kind": "beyond_tolerance", "size_mismatch", "no_golden", "stale_golden"
// ("pass" for Pass, which writes no record).
const char* goldenFailureKind(GoldenVerdict verdict);

// One scene's approved images.
struct GoldenSet {
  std::filesystem::path folder;                        // GOLDEN/<scene name>
  std::map<std::string, std::filesystem::path> files;  // mode name -> folder/<mode>.png
  GoldenTolerance tolerance;                           // folder/tolerance.json, or the defaults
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

// Lists root/<scene name> and reads its tolerance; throws InputError on an unreadable folder or a
// bad tolerance.json.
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
  std::filesystem::path golden;  // the golden compared with; NoGolden: where it would be
  Png8 golden_image;             // empty for NoGolden
};

GoldenJudgement judgeAgainstGolden(const GoldenSet& set, const std::string& mode, const ActualImage& actual);

// --json's row for a judged image (NoGolden has none).
nlohmann::ordered_json goldenResultJson(const std::string& scene, const std::string& mode,
                                        const GoldenJudgement& judgement, const GoldenTolerance& tolerance);

// A failure's files from an earlier run describe a failure that is gone once the image passes.
void removeEarlierFailure(const std::filesystem::path& base);

// What a failure says: its record's message, and for BeyondTolerance the worst pixel as idiff
// reports it.
struct GoldenFailureNote {
  std::string message;
  std::string worst_pixel;
};

// For a judgement other than Pass: writes base-actual.png, and with a golden base-expected.png,
// for BeyondTolerance base-side-by-side.png, then base-failure.json; `base` is OUTPUT/<scene>-<mode>.
GoldenFailureNote writeGoldenFailure(const GoldenJudgement& judgement, const SceneDesc& scene, const std::string& mode,
                                     const std::filesystem::path& base, const ActualImage& actual,
                                     const GoldenTolerance& tolerance, const ImageTags& tags, const RunInfo& run);

// The goldens of `set` whose modes are not in `rendered`: mode name -> file.
std::map<std::string, std::filesystem::path> staleGoldens(const GoldenSet& set, const std::set<std::string>& rendered);

// Writes base-failure.json for a stale golden; returns its message.
std::string writeStaleGoldenRecord(const SceneDesc& scene, const std::string& mode, const std::filesystem::path& file,
                                   const std::filesystem::path& base, const RunInfo& run);

// --update: the image becomes set.folder/<mode>.png (reproducible tags); a stale golden is removed
// (InputError when it cannot be); a folder without tolerance.json gets the defaults.
void approveGolden(const GoldenSet& set, const std::string& scene, const std::string& mode, const ActualImage& actual);
void removeStaleGolden(const std::filesystem::path& file);
void writeToleranceIfMissing(const GoldenSet& set);

}  // namespace tf
