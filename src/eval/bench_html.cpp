// The HTML report of the benchmark (see bench_html.h).
#include "eval/bench_html.h"

#include "core/markup_text.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/number_text.h"

namespace tf {

namespace {

const char* kStyle = R"(
body { font-family: "DejaVu Sans", sans-serif; margin: 1.5em; color: #222; max-width: 1800px; }
h1 { margin-bottom: 0.2em; }
h2 { margin-top: 1.8em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: right; }
th { background: #eee; }
td:first-child, th:first-child { text-align: left; }
td.fail { color: #b00; font-weight: bold; }
code { background: #f3f3f3; padding: 0.1em 0.3em; word-break: break-all; }
figure { margin: 0.8em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; image-rendering: pixelated; }
figcaption { font-size: 0.85em; color: #555; max-width: 1200px; }
.meta { font-size: 0.9em; color: #444; }
)";

std::string cell(const std::string& text, bool fail = false) {
  return std::string(fail ? "<td class=\"fail\">" : "<td>") + htmlText(text) + "</td>";
}

void figure(std::ostringstream& html, const std::string& src, const std::string& alt, const std::string& caption) {
  html << "<figure><img src=\"" << htmlText(urlPath(src)) << "\" alt=\"" << htmlText(alt) << "\"><figcaption>"
       << htmlText(caption) << "</figcaption></figure>\n";
}

void sceneSection(std::ostringstream& html, const SceneBench& s, const BenchRunInfo& info) {
  html << "<h2 id=\"" << htmlText(urlPath(s.scene)) << "\">" << htmlText(s.scene) << "</h2>\n";
  html << "<p class=\"meta\"><code>" << htmlText(s.file) << "</code>, " << s.width << "x" << s.height << ", "
       << s.reference.covered_pixels << " covered pixels; reference K vs 4K RMSE "
       << formatNumber("%.6f", s.reference.k_vs_4k.rmse) << " (" << (s.converged ? "converged" : "NOT converged")
       << "). " << htmlText(s.description) << "</p>\n";
  html << "<table><tr><th>mode</th><th>kind</th><th>time ms</th><th>runs min-max</th><th>wall "
          "ms</th><th>RMSE</th><th>PSNR dB</th>"
          "<th>max error</th><th>NaN/Inf</th><th>outside [0, 1]</th><th>max RMSE</th><th>result</th></tr>\n";
  for (const auto& r : s.modes)
    html << "<tr>" << cell(r.name) << cell(modeFamilyName(r.family)) << cell(formatNumber("%.3f", r.time_ms()))
         << cell(formatNumber("%.3f", r.timeRange().first) + "-" + formatNumber("%.3f", r.timeRange().second))
         << cell(formatNumber("%.3f", r.wall_ms)) << cell(formatNumber("%.5f", r.metrics.rmse))
         << cell(formatNumber("%.2f", r.metrics.psnr)) << cell(formatNumber("%.4f", r.metrics.max_abs))
         << cell(std::to_string(r.metrics.non_finite)) << cell(std::to_string(r.metrics.out_of_range))
         << cell(r.bound ? formatNumber("%.4g", *r.bound) : "-") << cell(r.pass ? "pass" : "FAIL", !r.pass)
         << "</tr>\n";
  html << "</table>\n";
  if (const auto uncertain = uncertainOrderings(s); !uncertain.empty()) {
    html << "<p class=\"meta\">Order uncertain (their runs overlap, so this run does not say which is faster):";
    for (const auto& [a, b] : uncertain) html << " " << htmlText(a->name) << " and " << htmlText(b->name) << ";";
    html << "</p>\n";
  }
  auto found = info.pictures.find(s.scene);
  if (found == info.pictures.end()) {
    html << "<p>No error pictures for this scene (the plotting script did not run; see the bench output).</p>\n";
    return;
  }
  const ScenePictures& p = found->second;
  std::string scale;
  if (p.layout.contains("error_map") && p.layout["error_map"].contains("vmax"))
    scale = formatNumber("%.3g", p.layout["error_map"]["vmax"].get<double>());
  figure(html, p.error_map, s.scene + ": error per mode",
         "Each mode's per-pixel error against the ground truth in linear light (RMS over R, G, B), one colour "
         "scale for all panels (viridis, 0 to " +
             scale +
             ", the 99.5th percentile; brighter is clipped); grey: "
             "no object, magenta: NaN/Inf.");
  std::string window;
  if (p.layout.contains("crops") && p.layout["crops"].contains("window")) {
    const auto& w = p.layout["crops"]["window"];
    window = std::to_string(w[2].get<int>()) + "x" + std::to_string(w[3].get<int>()) + " window at (" +
             std::to_string(w[0].get<int>()) + ", " + std::to_string(w[1].get<int>()) + ")";
  }
  const bool focused = p.layout.contains("crops") && p.layout["crops"].value("focus", nlohmann::json()).is_string();
  figure(html, p.crops, s.scene + ": crops",
         "The " + window +
             (focused ? " where " + p.layout["crops"]["focus"].get<std::string>() + " differs most from the other modes"
                      : std::string(" where the modes' errors differ most")) +
             " (boxed on the thumbnail), truth and each mode enlarged with nearest neighbour: blur and aliasing show "
             "here.");
  if (!p.focus.empty()) {
    const auto& f = p.layout["focus"];
    figure(html, p.focus, s.scene + ": " + f.value("mode", "") + " against " + f.value("baseline", ""),
           "Per pixel, the error of " + f.value("mode", "") + " minus that of " + f.value("baseline", "") +
               " (blue: " + f.value("mode", "") + " closer to the truth, on " +
               formatNumber("%.1f", 100 * f.value("closer_fraction", 0.0)) +
               "% of the pixels; red: " + f.value("baseline", "") + " closer, on " +
               formatNumber("%.1f", 100 * f.value("farther_fraction", 0.0)) + "%).");
  }
  figure(html, p.signed_map, s.scene + ": signed error",
         "Signed error (mean over R, G, B of mode - truth): red brighter than the truth, blue darker.");
}

}  // namespace

std::string benchHtml(const std::vector<SceneBench>& scenes, const BenchRunInfo& info) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>texfilter bench</title><style>"
       << kStyle << "</style></head><body>\n";
  html << "<h1>texfilter bench</h1>\n";
  html << "<p class=\"meta\">Command: <code>" << htmlText(info.run.command_line) << "</code><br>texfilter "
       << htmlText(info.run.version) << " (commit " << htmlText(info.run.git_commit) << "), device "
       << htmlText(info.run.device) << " (driver " << htmlText(info.run.driver) << "), " << htmlText(info.run.date)
       << ". Times: median of " << info.runs << " runs after a warm-up (GPU timestamps; the CPU peer: wall clock on "
       << info.peer_threads
       << " threads). Errors in linear light against the supersampled ground truth over the covered pixels. "
          "Every number: <a href=\"report.json\">report.json</a>, <a href=\"report.md\">report.md</a>.</p>\n";

  html << "<table><tr><th>scene</th><th>result</th><th>reference K vs 4K RMSE</th><th>best RMSE</th>"
          "<th>converged</th><th>modes outside their bound or with NaN/Inf</th></tr>\n";
  for (const auto& s : scenes) {
    std::string failing;
    for (const auto& r : s.modes)
      if (!r.pass) failing += (failing.empty() ? "" : ", ") + r.name;
    html << "<tr><td><a href=\"#" << htmlText(urlPath(s.scene)) << "\">" << htmlText(s.scene) << "</a></td>"
         << cell(s.pass ? "pass" : "FAIL", !s.pass) << cell(formatNumber("%.5f", s.reference.k_vs_4k.rmse))
         << cell(formatNumber("%.5f", s.best_rmse)) << cell(s.converged ? "yes" : "no", !s.converged)
         << cell(failing.empty() ? "-" : failing) << "</tr>\n";
  }
  html << "</table>\n";

  const BenchSummary summary = summarizeBench(scenes, info.error_budget, info.focus, info.baseline);
  html << "<h2>Which filter should I use?</h2>\n<p>The fastest mode per scene whose RMSE is within "
       << formatNumber("%.4g", summary.error_budget) << " (<code>--error-budget</code>):</p>\n";
  html << "<table><tr><th>scene</th><th>fastest within the budget</th><th>time ms</th><th>RMSE</th></tr>\n";
  for (const auto& c : summary.choices)
    html << "<tr>" << cell(c.scene)
         << (c.mode ? cell(*c.mode) + cell(formatNumber("%.3f", c.time_ms)) + cell(formatNumber("%.5f", c.rmse))
                    : cell("none (most accurate: " + c.most_accurate + ")", true) + cell("-") +
                          cell(formatNumber("%.5f", c.best_rmse)))
         << "</tr>\n";
  html << "</table>\n<p>How many scenes each mode is on the Pareto frontier of (no other mode both at most as slow "
          "and at most as wrong):</p>\n<table><tr><th>mode</th><th>kind</th><th>on the frontier</th></tr>\n";
  for (const auto& c : summary.frontier)
    html << "<tr>" << cell(c.mode) << cell(modeFamilyName(c.family))
         << cell(std::to_string(c.frontier_scenes) + " of " + std::to_string(c.scenes) + " scenes") << "</tr>\n";
  html << "</table>\n";
  if (!summary.focus.empty()) {
    html << "<h2>" << htmlText(summary.focus) << " against its baseline</h2>\n<table><tr><th>scene</th>"
         << "<th>baseline</th><th>result</th><th>RMSE</th><th>baseline RMSE</th><th>time ms</th><th>baseline ms</th>"
         << "</tr>\n";
    for (const auto& f : summary.focus_results)
      html << "<tr>" << cell(f.scene) << cell(f.baseline.empty() ? "-" : f.baseline)
           << cell(f.verdict.empty() ? "-" : f.verdict, f.verdict == "loses") << cell(formatNumber("%.5f", f.rmse))
           << cell(formatNumber("%.5f", f.baseline_rmse)) << cell(formatNumber("%.3f", f.time_ms))
           << cell(formatNumber("%.3f", f.baseline_time_ms)) << "</tr>\n";
    html << "</table>\n";
  }
  if (!info.plot.empty())
    figure(html, info.plot, "error against time",
           "RMSE against the ground truth over time per frame, both on log axes, one panel per scene; the dashed "
           "step is the Pareto frontier, the dotted line the scene's bound.");

  for (const auto& s : scenes) sceneSection(html, s, info);
  html << "</body></html>\n";
  return html.str();
}

}  // namespace tf
