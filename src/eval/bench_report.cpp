// Markdown and JSON of the benchmark, and the plot.
#include "eval/bench_report.h"

#include "core/markup_text.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/install_paths.h"
#include "core/number_text.h"

namespace tf {

namespace {

// JSON has no NaN or infinity: both are null (e.g. the PSNR of identical images), as in check and compare.
nlohmann::json number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string samplesLine(const ReferenceImage& ref) {
  std::ostringstream s;
  s << "K = " << ref.min_axis * ref.min_axis << " samples per pixel at least (" << ref.min_axis << "x" << ref.min_axis
    << " strata, more where the pre-image is larger), mean " << formatNumber("%.0f", ref.mean_samples) << ", max "
    << formatNumber("%.0f", ref.max_samples) << "; 4K = four nested passes, " << ref.total_samples
    << " samples in all, " << ref.draws << " draws in " << formatNumber("%.1f", ref.seconds) << " s";
  return s.str();
}

std::string summaryMarkdown(const BenchSummary& summary, size_t scene_count) {
  std::ostringstream md;
  md << "## Which filter should I use?\n\n";
  md << "The fastest mode per scene whose RMSE is within " << formatNumber("%.4g", summary.error_budget)
     << " (`--error-budget`), and how many of the " << scene_count
     << " scenes each mode is on the Pareto frontier of (no other mode both at most as slow and at most as wrong).\n\n";
  md << "| scene | fastest within the budget | time ms | RMSE |\n|---|---|---|---|\n";
  for (const auto& c : summary.choices) {
    if (c.mode)
      md << "| " << markdownText(c.scene) << " | " << markdownText(*c.mode) << " | " << formatNumber("%.3f", c.time_ms)
         << " | " << formatNumber("%.5f", c.rmse) << " |\n";
    else
      md << "| " << markdownText(c.scene) << " | none (most accurate: " << markdownText(c.most_accurate) << ") | - | "
         << formatNumber("%.5f", c.best_rmse) << " |\n";
  }
  md << "\n| mode | kind | on the frontier in |\n|---|---|---|\n";
  for (const auto& c : summary.frontier)
    md << "| " << markdownText(c.mode) << " | " << modeFamilyName(c.family) << " | " << c.frontier_scenes << " of "
       << c.scenes << " scenes |\n";
  md << "\n";
  if (!summary.focus.empty()) {
    md << "### " << markdownText(summary.focus) << " against its baseline (`--focus`)\n\n"
       << "| scene | baseline | result | RMSE | baseline RMSE | time ms | baseline ms "
          "|\n|---|---|---|---|---|---|---|\n";
    for (const auto& f : summary.focus_results)
      md << "| " << markdownText(f.scene) << " | " << (f.baseline.empty() ? "-" : markdownText(f.baseline)) << " | "
         << (f.verdict.empty() ? "-" : f.verdict) << " | " << formatNumber("%.5f", f.rmse) << " | "
         << formatNumber("%.5f", f.baseline_rmse) << " | " << formatNumber("%.3f", f.time_ms) << " | "
         << formatNumber("%.3f", f.baseline_time_ms) << " |\n";
    md << "\n";
  }
  return md.str();
}

nlohmann::json summaryJson(const BenchSummary& summary) {
  nlohmann::json frontier = nlohmann::json::array();
  for (const auto& c : summary.frontier)
    frontier.push_back({{"mode", c.mode},
                        {"family", modeFamilyName(c.family)},
                        {"frontier_scenes", c.frontier_scenes},
                        {"scenes", c.scenes}});
  nlohmann::json choices = nlohmann::json::array();
  for (const auto& c : summary.choices)
    choices.push_back({{"scene", c.scene},
                       {"mode", c.mode ? nlohmann::json(*c.mode) : nlohmann::json(nullptr)},
                       {"time_ms", c.mode ? number(c.time_ms) : nlohmann::json(nullptr)},
                       {"rmse", c.mode ? number(c.rmse) : nlohmann::json(nullptr)},
                       {"most_accurate", c.most_accurate},
                       {"best_rmse", number(c.best_rmse)}});
  nlohmann::json focus = nlohmann::json::array();
  for (const auto& f : summary.focus_results)
    focus.push_back({{"scene", f.scene},
                     {"mode", summary.focus},
                     {"baseline", f.baseline.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.baseline)},
                     {"verdict", f.verdict.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.verdict)},
                     {"rmse", number(f.rmse)},
                     {"baseline_rmse", number(f.baseline_rmse)},
                     {"time_ms", number(f.time_ms)},
                     {"baseline_time_ms", number(f.baseline_time_ms)}});
  return {{"error_budget", summary.error_budget},
          {"pareto_frontier", frontier},
          {"fastest_within_budget", choices},
          {"focus", focus}};
}

}  // namespace

std::filesystem::path plotScriptPath() { return dataPaths().tools / "plot_error_vs_time.py"; }
std::filesystem::path errorMapScriptPath() { return dataPaths().tools / "plot_error_maps.py"; }

std::string benchMarkdown(const std::vector<SceneBench>& scenes, const BenchRunInfo& info) {
  std::ostringstream md;
  md << "# texfilter bench\n\n";
  md << "Device: " << info.run.device << ". Errors in linear light against the ground truth (the box-filtered "
     << "integral of level 0, bilinear, over each pixel's pre-image, by stratified supersampling), over the pixels an "
     << "object covers; scenes rendered unlit. Times: one warm-up, then the median of " << info.runs
     << " runs taken round-robin over the modes (so a change in the machine's load falls on all of them); GPU = "
        "timestamps around the draw, wall = submit to fence (incl. the image copy); the CPU peer "
     << "(OpenImageIO) has wall clock only, on " << info.peer_threads << " threads. Tables are sorted by time (GPU for "
     << "device modes, wall for the CPU peer); ns/pixel divides it by the covered pixels. Extra memory: beyond the "
     << "base texture (level 0).\n\n";
  md << runInfoMarkdown(info.run) << "\n";
  md << "Pictures: report.html (open it in a browser) shows the tables with the plot"
     << (info.plot.empty() ? "" : " (" + info.plot + ")")
     << " and, per scene, each mode's error against the truth and enlarged crops where the modes differ most.\n\n";

  md << "| scene | result | reference K vs 4K RMSE | best RMSE | converged | modes outside their bound or with "
        "NaN/Inf |\n";
  md << "|---|---|---|---|---|---|\n";
  for (const auto& s : scenes) {
    std::string failing;
    for (const auto& r : s.modes)
      if (!r.pass) failing += (failing.empty() ? "" : ", ") + markdownText(r.name);
    if (s.reference.non_finite) failing += std::string(failing.empty() ? "" : ", ") + "the reference";
    md << "| " << markdownText(s.scene) << " | " << (s.pass ? "pass" : "**FAIL**") << " | "
       << formatNumber("%.5f", s.reference.k_vs_4k.rmse) << " | " << formatNumber("%.5f", s.best_rmse) << " | "
       << (s.converged ? "yes" : "**no**") << " | " << (failing.empty() ? "-" : failing) << " |\n";
  }
  md << "\n";
  md << summaryMarkdown(summarizeBench(scenes, info.error_budget, info.focus, info.baseline), scenes.size());

  for (const auto& s : scenes) {
    md << "## " << markdownText(s.scene) << "\n\n";
    auto pictures = info.pictures.find(s.scene);
    if (pictures != info.pictures.end())
      md << "Pictures: [error per mode](" << urlPath(pictures->second.error_map) << "), [signed error]("
         << urlPath(pictures->second.signed_map) << "), [crops where the modes differ most]("
         << urlPath(pictures->second.crops) << ").\n\n";
    md << markdownText(s.file) << ", " << s.width << "x" << s.height << ", " << s.reference.covered_pixels
       << " covered pixels, base texture " << s.base_bytes << " bytes; footprints: longest axis "
       << formatNumber("%.4g", s.max_major_texels) << " texels, anisotropy up to "
       << formatNumber("%.4g", s.max_anisotropy) << ", " << s.degenerate_footprints << " degenerate.";
    if (!s.description.empty()) md << " " << markdownText(s.description);
    md << "\n\n";
    md << "Reference: " << samplesLine(s.reference) << ". Convergence: K vs 4K RMSE "
       << formatNumber("%.6f", s.reference.k_vs_4k.rmse) << " (max "
       << formatNumber("%.5f", s.reference.k_vs_4k.max_abs) << ") against the best mode's RMSE "
       << formatNumber("%.5f", s.best_rmse) << ": " << (s.converged ? "converged" : "**not converged**")
       << " (bound: " << kConvergenceFraction << "x the best, or " << kConvergenceFloor
       << "x the reference's RMS value " << formatNumber("%.4g", s.reference_rms)
       << " where that is larger). NaN/Inf pixels in the reference: " << s.reference.non_finite << ".\n\n";
    if (!s.peer_note.empty()) md << "CPU peer: " << s.peer_note << ".\n\n";
    md << "| mode | kind | time ms | runs min-max | GPU ms | wall ms | ns/pixel | RMSE | PSNR dB | max error | NaN/Inf "
          "| outside [0, 1] | extra bytes | extra/base | max RMSE | result |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : s.modes) {
      const double ns_per_pixel =
          s.reference.covered_pixels ? 1e6 * r.time_ms() / double(s.reference.covered_pixels) : 0;
      md << "| " << markdownText(r.name) << " | " << modeFamilyName(r.family) << " | "
         << formatNumber("%.3f", r.time_ms()) << " | " << formatNumber("%.3f", r.timeRange().first) << "-"
         << formatNumber("%.3f", r.timeRange().second) << " | "
         << (r.family == ModeFamily::Cpu ? std::string("-") : formatNumber("%.3f", r.gpu_ms)) << " | "
         << formatNumber("%.3f", r.wall_ms) << " | " << formatNumber("%.1f", ns_per_pixel) << " | "
         << formatNumber("%.5f", r.metrics.rmse) << " | " << formatNumber("%.2f", r.metrics.psnr) << " | "
         << formatNumber("%.4f", r.metrics.max_abs) << " | " << r.metrics.non_finite << " | " << r.metrics.out_of_range
         << " | " << r.extra_bytes << (r.extra_what.empty() ? "" : " (" + r.extra_what + ")") << " | "
         << formatNumber("%.3f", r.extra_ratio) << " | "
         << (r.bound ? formatNumber("%.4g", *r.bound) : std::string("-")) << " | " << (r.pass ? "pass" : "**FAIL**")
         << " |\n";
    }
    md << "\n";
    if (const auto uncertain = uncertainOrderings(s); !uncertain.empty()) {
      md << "Order uncertain (their runs' ranges overlap, so this run does not say which is faster):";
      for (const auto& [a, b] : uncertain)
        md << " " << markdownText(a->name) << " and " << markdownText(b->name) << ";";
      md << "\n\n";
    }
  }
  return md.str();
}

nlohmann::json benchJson(const std::vector<SceneBench>& scenes, const BenchRunInfo& info) {
  nlohmann::json root;
  root["format_version"] = kReportFormatVersion;  // the layout check and compare share (run_info.h)
  root["run"] = runInfoJson(info.run);
  root["device"] = info.run.device;
  root["runs"] = info.runs;
  root["peer_threads"] = info.peer_threads;
  root["command"] = info.run.command_line;
  root["plot"] = info.plot.empty() ? nlohmann::json(nullptr) : nlohmann::json(info.plot);
  root["images_dir"] = info.images_dir.empty() ? nlohmann::json(nullptr) : nlohmann::json(info.images_dir);
  root["summary"] = summaryJson(summarizeBench(scenes, info.error_budget, info.focus, info.baseline));
  root["convergence_fraction"] = kConvergenceFraction;
  root["convergence_floor"] = kConvergenceFloor;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : scenes) {
    const ReferenceImage& ref = s.reference;
    nlohmann::json scene{{"scene", s.scene},
                         {"file", s.file},
                         {"description", s.description},
                         {"width", s.width},
                         {"height", s.height},
                         {"base_bytes", s.base_bytes},
                         {"pass", s.pass},
                         {"converged", s.converged},
                         {"best_rmse", number(s.best_rmse)},
                         {"reference_rms", number(s.reference_rms)},
                         {"peer", s.peer_note},
                         {"max_major_texels", number(s.max_major_texels)},
                         {"max_anisotropy", number(s.max_anisotropy)},
                         {"degenerate_footprints", s.degenerate_footprints}};
    scene["reference"] = {{"device", s.truth_device.empty() ? s.device : s.truth_device},
                          {"k_min", ref.min_axis * ref.min_axis},
                          {"min_strata_per_axis", ref.min_axis},
                          {"covered_pixels", ref.covered_pixels},
                          {"mean_samples_k", ref.mean_samples},
                          {"max_samples_k", ref.max_samples},
                          {"total_samples_4k", ref.total_samples},
                          {"draws", ref.draws},
                          {"row_pixels_planned", ref.row_pixels_planned},
                          {"row_pixels_below_fixed_costs", ref.row_pixels_below_fixed_costs},
                          {"row_replaced_area_samples", ref.row_replaced_area_samples},
                          {"row_fixed_costs", ref.row_fixed_costs},
                          {"row_box_pixels", ref.row_box_pixels},
                          {"row_boxes", ref.row_boxes},
                          {"row_tables", ref.row_tables},
                          {"table_seconds", ref.table_seconds},
                          {"seconds", ref.seconds},
                          {"non_finite", ref.non_finite},
                          {"k_vs_4k_rmse", number(ref.k_vs_4k.rmse)},
                          {"k_vs_4k_max", number(ref.k_vs_4k.max_abs)},
                          {"k_vs_4k_psnr", number(ref.k_vs_4k.psnr)}};
    nlohmann::json modes = nlohmann::json::array();
    for (const auto& r : s.modes) {
      modes.push_back(
          {{"mode", r.name},
           {"family", modeFamilyName(r.family)},
           {"time_ms", number(r.time_ms())},
           {"time_ms_min", number(r.timeRange().first)},
           {"time_ms_max", number(r.timeRange().second)},
           {"gpu_ms", r.family == ModeFamily::Cpu ? nlohmann::json(nullptr) : number(r.gpu_ms)},
           {"wall_ms", number(r.wall_ms)},
           {"ns_per_covered_pixel", number(ref.covered_pixels ? 1e6 * r.time_ms() / double(ref.covered_pixels) : 0.0)},
           {"gpu_ms_runs", r.gpu_ms_runs},
           {"wall_ms_runs", r.wall_ms_runs},
           {"rmse", number(r.metrics.rmse)},
           {"psnr", number(r.metrics.psnr)},
           {"max_abs", number(r.metrics.max_abs)},
           {"pixels", r.metrics.pixels},
           {"non_finite", r.metrics.non_finite},
           {"out_of_range", r.metrics.out_of_range},
           {"extra_bytes", r.extra_bytes},
           {"extra_ratio", number(r.extra_ratio)},
           {"extra_what", r.extra_what},
           {"max_rmse", r.bound ? number(*r.bound) : nlohmann::json(nullptr)},
           {"pass", r.pass}});
    }
    scene["modes"] = modes;
    nlohmann::json uncertain = nlohmann::json::array();
    for (const auto& [a, b] : uncertainOrderings(s)) uncertain.push_back({a->name, b->name});
    scene["uncertain_orderings"] = uncertain;
    const bool has_focus = !info.focus.empty() && std::any_of(s.modes.begin(), s.modes.end(), [&](const ModeResult& r) {
      return r.name == info.focus;
    });
    scene["focus_baseline"] =
        has_focus ? nlohmann::json(focusBaseline(s, info.focus, info.baseline)) : nlohmann::json(nullptr);
    auto pictures = info.pictures.find(s.scene);
    scene["pictures"] = pictures == info.pictures.end() ? nlohmann::json(nullptr)
                                                        : nlohmann::json{{"error_map", pictures->second.error_map},
                                                                         {"signed_map", pictures->second.signed_map},
                                                                         {"crops", pictures->second.crops},
                                                                         {"layout", pictures->second.layout}};
    list.push_back(scene);
  }
  root["scenes"] = list;
  root["focus"] =
      info.focus.empty() ? nlohmann::json(nullptr) : nlohmann::json{{"mode", info.focus}, {"baseline", info.baseline}};
  return root;
}

namespace {

// Runs the script `script_path` names with `args` under the plotting interpreter; "" on success, else why not and the
// command to run by hand (the last line the script printed says what went wrong).
std::string runPlotScript(std::filesystem::path (*script_path)(), const std::vector<std::string>& args) {
  const char* env = std::getenv("TEXFILTER_PLOT_PYTHON");
  const std::string python = env && *env ? env : kPlotPython;
  std::filesystem::path script;
  try {
    script = script_path();  // throws when the installed data folder is missing
  } catch (const InputError& e) {
    return e.what();
  }
  std::string command = python + " " + shellQuote(script.string());
  for (const auto& arg : args) command += " " + shellQuote(arg);
  std::error_code ec;
  if (!std::filesystem::exists(python, ec))
    return python + " not found (install python3-matplotlib: tools/deps.sh); to plot later: " + command;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return "cannot start " + python + "; to plot later: " + command;
  std::string output;
  char buffer[1024];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
  int status = ::pclose(pipe);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  auto last_newline = output.rfind('\n');
  std::string last_line = last_newline == std::string::npos ? output : output.substr(last_newline + 1);
  return "the plotting script failed (" + last_line + "); to plot later: " + command;
}

}  // namespace

std::string plotErrorVsTime(const std::filesystem::path& json_file, const std::filesystem::path& png_file) {
  return runPlotScript(plotScriptPath, {json_file.string(), png_file.string()});
}

std::string plotErrorMaps(const std::filesystem::path& json_file, const std::filesystem::path& exr_dir,
                          const std::filesystem::path& out_dir) {
  return runPlotScript(errorMapScriptPath, {json_file.string(), exr_dir.string(), out_dir.string()});
}

std::optional<ScenePictures> readScenePictures(const std::filesystem::path& report_dir,
                                               const std::filesystem::path& dir, const std::string& scene) {
  std::ifstream in(report_dir / dir / (scene + "-pictures.json"));
  if (!in) return std::nullopt;
  ScenePictures pictures;
  try {
    pictures.layout = nlohmann::json::parse(in);
    auto file = [&](const char* key) { return (dir / pictures.layout.at(key).at("file").get<std::string>()).string(); };
    pictures.error_map = file("error_map");
    pictures.signed_map = file("signed_map");
    pictures.crops = file("crops");
    if (pictures.layout.contains("focus") && pictures.layout.at("focus").is_object()) pictures.focus = file("focus");
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  for (const auto& f : {pictures.error_map, pictures.signed_map, pictures.crops})
    if (!std::filesystem::exists(report_dir / f)) return std::nullopt;
  if (!pictures.focus.empty() && !std::filesystem::exists(report_dir / pictures.focus)) pictures.focus.clear();
  return pictures;
}

std::string benchSummaryText(const BenchSummary& summary) {
  std::ostringstream out;
  out << "on the Pareto frontier (no other mode both faster and more accurate), in how many scenes:";
  const char* separator = " ";
  for (const auto& c : summary.frontier)
    if (c.frontier_scenes) {
      out << separator << c.mode << " " << c.frontier_scenes << " of " << c.scenes;
      separator = ", ";
    }
  out << "\nfastest mode within RMSE " << formatNumber("%.4g", summary.error_budget) << " (--error-budget):\n";
  for (const auto& c : summary.choices) {
    out << "  " << c.scene << ": ";
    if (c.mode)
      out << *c.mode << " (" << formatNumber("%.3f", c.time_ms) << " ms, RMSE " << formatNumber("%.5f", c.rmse)
          << ")\n";
    else
      out << "none; the most accurate is " << c.most_accurate << " (RMSE " << formatNumber("%.5f", c.best_rmse)
          << ")\n";
  }
  if (!summary.focus.empty()) {
    out << "focus " << summary.focus << ", where it wins and loses against its baseline (RMSE, time):\n";
    if (summary.focus_results.empty()) out << "  no scene lists it\n";
    for (const auto& f : summary.focus_results) {
      out << "  " << f.scene << ": ";
      if (f.baseline.empty()) {
        out << "no other mode to compare with\n";
        continue;
      }
      out << f.verdict << " against " << f.baseline << ": RMSE " << formatNumber("%.5f", f.rmse) << " vs "
          << formatNumber("%.5f", f.baseline_rmse) << " ("
          << formatNumber("%.3g", f.baseline_rmse > 0 ? f.rmse / f.baseline_rmse : 1.0) << "x), "
          << formatNumber("%.3f", f.time_ms) << " vs " << formatNumber("%.3f", f.baseline_time_ms) << " ms ("
          << formatNumber("%.3g", f.baseline_time_ms > 0 ? f.time_ms / f.baseline_time_ms : 1.0) << "x)\n";
    }
  }
  return out.str();
}

}  // namespace tf
