// The benchmark's answer across scenes to "which filter should I use?": how many scenes each mode
// is on the Pareto frontier of (no other mode both at most as slow and at most as wrong, one of
// them strictly), and per scene the fastest mode whose RMSE is within an error budget.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eval/filter_bench.h"

namespace tf {

inline constexpr double kDefaultErrorBudget = 0.02;  // RMSE in linear light, about 5/255 near mid-grey

struct FrontierCount {
  std::string mode;
  ModeFamily family = ModeFamily::Custom;
  int frontier_scenes = 0;  // scenes where it is on the frontier
  int scenes = 0;           // scenes that ran it
};

struct BudgetChoice {
  std::string scene;
  std::optional<std::string> mode;  // the fastest within the budget; none when no mode meets it
  double time_ms = 0;
  double rmse = 0;
  std::string most_accurate;  // the mode with the lowest RMSE, for when none meets the budget
  double best_rmse = 0;
};

// `bench --focus MODE`: the mode against its baseline in one scene.
struct FocusResult {
  std::string scene;
  std::string baseline;  // "" when the scene lists no baseline to compare with
  double rmse = 0, baseline_rmse = 0;
  double time_ms = 0, baseline_time_ms = 0;
  // "wins" (more accurate and not slower), "loses" (less accurate and not faster), "more
  // accurate, slower", "faster, less accurate", or "ties".
  std::string verdict;
};

struct BenchSummary {
  double error_budget = kDefaultErrorBudget;
  std::vector<FrontierCount> frontier;     // most frontier scenes first, then by name
  std::vector<BudgetChoice> choices;       // in scene order
  std::string focus;                       // the --focus mode, "" without
  std::vector<FocusResult> focus_results;  // the scenes that list it, in scene order
};

// A mode takes part when its RMSE and time are finite and it has no NaN/Inf pixels.
BenchSummary summarizeBench(const std::vector<SceneBench>& scenes, double error_budget, const std::string& focus = "",
                            const std::string& baseline = "");

// The baseline `focus` is compared with in `scene`: `wanted` when the scene has it, else
// hw-trilinear, else the scene's fastest hardware mode, else its fastest other mode ("" when the
// scene has no other mode).
std::string focusBaseline(const SceneBench& scene, const std::string& focus, const std::string& wanted);

// The modes of `scene` on its Pareto frontier, fastest first.
std::vector<const ModeResult*> paretoFrontier(const SceneBench& scene);

}  // namespace tf
