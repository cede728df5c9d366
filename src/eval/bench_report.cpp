// Markdown and JSON of the benchmark, and the plot.
#include "eval/bench_report.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "core/install_paths.h"

namespace tf {

namespace {

std::string fmt(const char* format, double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

nlohmann::json number(double value) {
  if (std::isnan(value)) return nullptr;
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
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
    << " strata, more where the pre-image is larger), mean " << fmt("%.0f", ref.mean_samples) << ", max "
    << fmt("%.0f", ref.max_samples) << "; 4K = four nested passes, " << ref.total_samples << " samples in all, "
    << ref.draws << " draws in " << fmt("%.1f", ref.seconds) << " s";
  return s.str();
}

}  // namespace

std::filesystem::path plotScriptPath() { return dataPaths().tools / "plot_error_vs_time.py"; }

std::string benchMarkdown(const std::vector<SceneBench>& scenes, const BenchRunInfo& info) {
  std::ostringstream md;
  md << "# texfilter bench\n\n";
  md << "Device: " << info.device << ". Errors in linear light against the ground truth (the box-filtered "
     << "integral of level 0, bilinear, over each pixel's pre-image, by stratified supersampling), over the pixels an "
     << "object covers; scenes rendered unlit. Times: one warm-up, then the median of " << info.runs
     << " runs taken round-robin over the modes (so a change in the machine's load falls on all of them); GPU = timestamps around the draw, wall = submit to fence (incl. the image copy); the CPU peer "
     << "(OpenImageIO) has wall clock only, on " << info.peer_threads << " threads. Tables are sorted by time (GPU for "
     << "device modes, wall for the CPU peer); ns/pixel divides it by the covered pixels. Extra memory: beyond the "
     << "base texture (level 0).\n\n";
  if (!info.command.empty()) md << "Command: `" << info.command << "`\n\n";

  md << "| scene | result | reference K vs 4K RMSE | best RMSE | converged | modes outside their bound or with "
        "NaN/Inf |\n";
  md << "|---|---|---|---|---|---|\n";
  for (const auto& s : scenes) {
    std::string failing;
    for (const auto& r : s.modes)
      if (!r.pass) failing += (failing.empty() ? "" : ", ") + r.name;
    if (s.reference.non_finite) failing += std::string(failing.empty() ? "" : ", ") + "the reference";
    md << "| " << s.scene << " | " << (s.pass ? "pass" : "**FAIL**") << " | " << fmt("%.5f", s.reference.k_vs_4k.rmse)
       << " | " << fmt("%.5f", s.best_rmse) << " | " << (s.converged ? "yes" : "**no**") << " | "
       << (failing.empty() ? "-" : failing) << " |\n";
  }
  md << "\n";

  for (const auto& s : scenes) {
    md << "## " << s.scene << "\n\n";
    md << "`" << s.file << "`, " << s.width << "x" << s.height << ", " << s.reference.covered_pixels
       << " covered pixels, base texture " << s.base_bytes << " bytes; footprints: longest axis "
       << fmt("%.4g", s.max_major_texels) << " texels, anisotropy up to " << fmt("%.4g", s.max_anisotropy) << ", "
       << s.degenerate_footprints << " degenerate.";
    if (!s.description.empty()) md << " " << s.description;
    md << "\n\n";
    md << "Reference: " << samplesLine(s.reference) << ". Convergence: K vs 4K RMSE "
       << fmt("%.6f", s.reference.k_vs_4k.rmse) << " (max " << fmt("%.5f", s.reference.k_vs_4k.max_abs)
       << ") against the best mode's RMSE " << fmt("%.5f", s.best_rmse) << ": "
       << (s.converged ? "converged" : "**not converged**") << " (bound: " << kConvergenceFraction
       << "x the best, or " << kConvergenceFloor << "x the reference's RMS value " << fmt("%.4g", s.reference_rms)
       << " where that is larger). NaN/Inf pixels in the reference: " << s.reference.non_finite << ".\n\n";
    if (!s.peer_note.empty()) md << "CPU peer: " << s.peer_note << ".\n\n";
    md << "| mode | kind | time ms | GPU ms | wall ms | ns/pixel | RMSE | PSNR dB | max error | NaN/Inf | extra bytes "
          "| extra/base | max RMSE | result |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : s.modes) {
      const double ns_per_pixel = s.reference.covered_pixels ? 1e6 * r.time_ms() / double(s.reference.covered_pixels) : 0;
      md << "| " << r.name << " | " << r.family << " | " << fmt("%.3f", r.time_ms()) << " | "
         << (r.family == "cpu" ? std::string("-") : fmt("%.3f", r.gpu_ms)) << " | " << fmt("%.3f", r.wall_ms) << " | "
         << fmt("%.1f", ns_per_pixel) << " | " << fmt("%.5f", r.metrics.rmse) << " | " << fmt("%.2f", r.metrics.psnr) << " | " << fmt("%.4f", r.metrics.max_abs)
         << " | " << r.metrics.non_finite << " | " << r.extra_bytes << (r.extra_what.empty() ? "" : " (" + r.extra_what + ")")
         << " | " << fmt("%.3f", r.extra_ratio) << " | " << (r.bound ? fmt("%.4g", *r.bound) : std::string("-")) << " | "
         << (r.pass ? "pass" : "**FAIL**") << " |\n";
    }
    md << "\n";
  }
  return md.str();
}

nlohmann::json benchJson(const std::vector<SceneBench>& scenes, const BenchRunInfo& info) {
  nlohmann::json root;
  root["device"] = info.device;
  root["runs"] = info.runs;
  root["peer_threads"] = info.peer_threads;
  root["command"] = info.command;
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
    scene["reference"] = {{"k_min", ref.min_axis * ref.min_axis},
                          {"min_strata_per_axis", ref.min_axis},
                          {"covered_pixels", ref.covered_pixels},
                          {"mean_samples_k", ref.mean_samples},
                          {"max_samples_k", ref.max_samples},
                          {"total_samples_4k", ref.total_samples},
                          {"draws", ref.draws},
                          {"seconds", ref.seconds},
                          {"non_finite", ref.non_finite},
                          {"k_vs_4k_rmse", number(ref.k_vs_4k.rmse)},
                          {"k_vs_4k_max", number(ref.k_vs_4k.max_abs)},
                          {"k_vs_4k_psnr", number(ref.k_vs_4k.psnr)}};
    nlohmann::json modes = nlohmann::json::array();
    for (const auto& r : s.modes) {
      modes.push_back({{"mode", r.name},
                       {"family", r.family},
                       {"time_ms", number(r.time_ms())},
                       {"gpu_ms", r.family == "cpu" ? nlohmann::json(nullptr) : number(r.gpu_ms)},
                       {"wall_ms", number(r.wall_ms)},
                       {"ns_per_covered_pixel",
                        number(ref.covered_pixels ? 1e6 * r.time_ms() / double(ref.covered_pixels) : 0.0)},
                       {"gpu_ms_runs", r.gpu_ms_runs},
                       {"wall_ms_runs", r.wall_ms_runs},
                       {"rmse", number(r.metrics.rmse)},
                       {"psnr", number(r.metrics.psnr)},
                       {"max_abs", number(r.metrics.max_abs)},
                       {"pixels", r.metrics.pixels},
                       {"non_finite", r.metrics.non_finite},
                       {"extra_bytes", r.extra_bytes},
                       {"extra_ratio", number(r.extra_ratio)},
                       {"extra_what", r.extra_what},
                       {"max_rmse", r.bound ? number(*r.bound) : nlohmann::json(nullptr)},
                       {"pass", r.pass}});
    }
    scene["modes"] = modes;
    list.push_back(scene);
  }
  root["scenes"] = list;
  return root;
}

std::string plotErrorVsTime(const std::filesystem::path& json_file, const std::filesystem::path& png_file) {
  const char* env = std::getenv("TEXFILTER_PLOT_PYTHON");
  const std::string python = env && *env ? env : kPlotPython;
  std::filesystem::path script;
  try {
    script = plotScriptPath();
  } catch (const InputError& e) {
    return e.what();
  }
  const std::string command = python + " " + shellQuote(script.string()) + " " +
                              shellQuote(json_file.string()) + " " + shellQuote(png_file.string());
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

}  // namespace tf
