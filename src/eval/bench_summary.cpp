// Pareto frontier counts and the fastest mode within an error budget (see bench_summary.h).
#include "eval/bench_summary.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tf {

namespace {

bool takesPart(const ModeResult& r) {
  return r.metrics.non_finite == 0 && std::isfinite(r.metrics.rmse) && std::isfinite(r.time_ms());
}

}  // namespace

std::vector<const ModeResult*> paretoFrontier(const SceneBench& scene) {
  std::vector<const ModeResult*> frontier;
  for (const auto& a : scene.modes) {
    if (!takesPart(a)) continue;
    bool dominated = false;
    for (const auto& b : scene.modes)
      if (&a != &b && takesPart(b) && b.time_ms() <= a.time_ms() && b.metrics.rmse <= a.metrics.rmse &&
          (b.time_ms() < a.time_ms() || b.metrics.rmse < a.metrics.rmse))
        dominated = true;
    if (!dominated) frontier.push_back(&a);
  }
  std::stable_sort(frontier.begin(), frontier.end(),
                   [](const ModeResult* a, const ModeResult* b) { return a->time_ms() < b->time_ms(); });
  return frontier;
}

BenchSummary summarizeBench(const std::vector<SceneBench>& scenes, double error_budget) {
  BenchSummary summary;
  summary.error_budget = error_budget;
  std::map<std::string, FrontierCount> counts;
  for (const auto& s : scenes) {
    for (const auto& r : s.modes) {
      FrontierCount& c = counts[r.name];
      c.mode = r.name;
      c.family = r.family;
      ++c.scenes;
    }
    for (const ModeResult* r : paretoFrontier(s)) ++counts[r->name].frontier_scenes;

    BudgetChoice choice;
    choice.scene = s.scene;
    const ModeResult* best = nullptr;
    const ModeResult* fastest = nullptr;
    for (const auto& r : s.modes) {
      if (!takesPart(r)) continue;
      if (!best || r.metrics.rmse < best->metrics.rmse) best = &r;
      if (r.metrics.rmse <= error_budget && (!fastest || r.time_ms() < fastest->time_ms())) fastest = &r;
    }
    if (best) {
      choice.most_accurate = best->name;
      choice.best_rmse = best->metrics.rmse;
    }
    if (fastest) {
      choice.mode = fastest->name;
      choice.time_ms = fastest->time_ms();
      choice.rmse = fastest->metrics.rmse;
    }
    summary.choices.push_back(choice);
  }
  for (auto& [name, c] : counts) summary.frontier.push_back(c);
  std::stable_sort(
      summary.frontier.begin(), summary.frontier.end(),
      [](const FrontierCount& a, const FrontierCount& b) { return a.frontier_scenes > b.frontier_scenes; });
  return summary;
}

}  // namespace tf
