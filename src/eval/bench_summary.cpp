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

std::string focusBaseline(const SceneBench& scene, const std::string& focus, const std::string& wanted) {
  auto has = [&](const std::string& name) {
    return name != focus &&
           std::any_of(scene.modes.begin(), scene.modes.end(), [&](const ModeResult& r) { return r.name == name; });
  };
  if (!wanted.empty() && has(wanted)) return wanted;
  if (has("hw-trilinear")) return "hw-trilinear";
  const ModeResult* fastest_hw = nullptr;
  const ModeResult* fastest = nullptr;
  for (const auto& r : scene.modes) {
    if (r.name == focus) continue;
    if (r.family == ModeFamily::Hardware && (!fastest_hw || r.time_ms() < fastest_hw->time_ms())) fastest_hw = &r;
    if (!fastest || r.time_ms() < fastest->time_ms()) fastest = &r;
  }
  return fastest_hw ? fastest_hw->name : fastest ? fastest->name : "";
}

BenchSummary summarizeBench(const std::vector<SceneBench>& scenes, double error_budget, const std::string& focus,
                            const std::string& baseline) {
  BenchSummary summary;
  summary.error_budget = error_budget;
  summary.focus = focus;
  for (const auto& s : scenes) {
    auto mode = [&](const std::string& name) -> const ModeResult* {
      for (const auto& r : s.modes)
        if (r.name == name) return &r;
      return nullptr;
    };
    const ModeResult* f = focus.empty() ? nullptr : mode(focus);
    if (!f) continue;
    FocusResult result;
    result.scene = s.scene;
    result.rmse = f->metrics.rmse;
    result.time_ms = f->time_ms();
    result.baseline = focusBaseline(s, focus, baseline);
    if (const ModeResult* b = mode(result.baseline)) {
      result.baseline_rmse = b->metrics.rmse;
      result.baseline_time_ms = b->time_ms();
      const bool better = f->metrics.rmse<b->metrics.rmse, worse = f->metrics.rmse> b->metrics.rmse;
      const bool faster = f->time_ms()<b->time_ms(), slower = f->time_ms()> b->time_ms();
      result.verdict = better && !slower  ? "wins"
                       : worse && !faster ? "loses"
                       : better           ? "more accurate, slower"
                       : worse            ? "faster, less accurate"
                                          : "ties";
    }
    summary.focus_results.push_back(result);
  }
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
