// The benchmark's reports: report.md (a table per scene, sorted by time), report.json (every
// number), and error_vs_time.png drawn by tools/plot_error_vs_time.py (matplotlib).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "eval/filter_bench.h"

namespace tf {

struct BenchRunInfo {
  std::string device;
  int runs = 5;
  int peer_threads = 2;
  std::string command;  // how the report was made
};

std::string benchMarkdown(const std::vector<SceneBench>& scenes, const BenchRunInfo& info);
nlohmann::json benchJson(const std::vector<SceneBench>& scenes, const BenchRunInfo& info);

// Runs the plotting script on `json_file`; returns an empty string when the plot was written,
// else why it was skipped and the command to run by hand.
std::string plotErrorVsTime(const std::filesystem::path& json_file, const std::filesystem::path& png_file);

// The script and the interpreter it needs: the Debian python3 with python3-matplotlib (the
// default python3 on PATH may be another one); TEXFILTER_PLOT_PYTHON names a different one.
std::filesystem::path plotScriptPath();
inline constexpr const char* kPlotPython = "/usr/bin/python3";

}  // namespace tf
