// The benchmark's reports: report.md (a table per scene, sorted by time), report.json (every
// number), error_vs_time.png drawn by tools/plot_error_vs_time.py and the error pictures drawn by
// tools/plot_error_maps.py (matplotlib); report.html is in bench_html.h.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/bench_summary.h"
#include "eval/filter_bench.h"
#include "eval/run_info.h"

namespace tf {

// The pictures of one scene (tools/plot_error_maps.py), as paths relative to the report's folder,
// and their layout (its SCENE-pictures.json: panels, colour scale, crop window).
struct ScenePictures {
  std::string error_map;
  std::string signed_map;
  std::string crops;
  std::string focus;  // the --focus mode against its baseline, "" without
  nlohmann::json layout;
};

struct BenchRunInfo {
  RunInfo run;
  int runs = 5;
  int peer_threads = 2;
  double error_budget = kDefaultErrorBudget;
  std::string plot;                               // error_vs_time.png relative to the report, "" if none
  std::map<std::string, ScenePictures> pictures;  // by scene name; a scene without is left out
  std::string images_dir;                         // relative folder of --images, "" without
  std::string focus;                              // --focus: the mode the pictures and summary follow
  std::string baseline;                           // --baseline, "" for each scene's default
};

std::string benchMarkdown(const std::vector<SceneBench>& scenes, const BenchRunInfo& info);
nlohmann::json benchJson(const std::vector<SceneBench>& scenes, const BenchRunInfo& info);
// The lines bench prints after its table: the frontier counts and the fastest mode per scene within the budget.
std::string benchSummaryText(const BenchSummary& summary);

// Runs the plotting script on `json_file`; returns an empty string when the plot was written,
// else why it was skipped and the command to run by hand.
std::string plotErrorVsTime(const std::filesystem::path& json_file, const std::filesystem::path& png_file);
// Runs tools/plot_error_maps.py: the error pictures of every scene in `json_file` from the EXRs in
// `exr_dir`, into `out_dir`; the same answer as plotErrorVsTime.
std::string plotErrorMaps(const std::filesystem::path& json_file, const std::filesystem::path& exr_dir,
                          const std::filesystem::path& out_dir);
// The pictures plot_error_maps.py wrote for `scene` into `dir` (relative to `report_dir`), read from its
// SCENE-pictures.json; nullopt when there is none.
std::optional<ScenePictures> readScenePictures(const std::filesystem::path& report_dir,
                                               const std::filesystem::path& dir, const std::string& scene);

// The scripts and the interpreter they need: the Debian python3 with python3-matplotlib (the
// default python3 on PATH may be another one); TEXFILTER_PLOT_PYTHON names a different one.
std::filesystem::path plotScriptPath();
std::filesystem::path errorMapScriptPath();
inline constexpr const char* kPlotPython = "/usr/bin/python3";

}  // namespace tf
