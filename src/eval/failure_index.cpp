// index.html of a check output folder: this run's results.
#include "eval/failure_index.h"

#include "core/markup_text.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

#include "eval/image_writer.h"
#include "eval/run_info.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

std::string text(const nlohmann::ordered_json& record, const char* key) {
  auto it = record.find(key);
  return it != record.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::string number(const nlohmann::ordered_json& record, const char* key, const char* format) {
  auto it = record.find(key);
  if (it == record.end() || !it->is_number()) return "&ndash;";
  char line[64];
  std::snprintf(line, sizeof(line), format, it->get<double>());
  return line;
}

// Links (and, for the side-by-side picture, the picture itself) to the files beside the index that
// the result names and that exist.
std::string imageLinks(const std::filesystem::path& folder, const nlohmann::ordered_json& result) {
  std::ostringstream html;
  auto images = result.find("images");
  if (images == result.end() || !images->is_object()) return "";
  std::string side = images->value("side_by_side", std::string());
  if (!side.empty() && std::filesystem::exists(folder / side))
    html << "<figure><a href=\"" << htmlText(urlPath(side)) << "\"><img src=\"" << htmlText(urlPath(side))
         << "\" alt=\"expected | actual | difference\"></a><figcaption>left: <b>expected</b> (the approved "
         << "golden) &middot; middle: <b>actual</b> (this run) &middot; right: the largest channel difference per "
         << "pixel</figcaption></figure>\n";
  html << "<p>";
  bool first = true;
  for (const auto& [label, file] : images->items()) {
    if (!file.is_string() || !std::filesystem::exists(folder / file.get<std::string>())) continue;
    html << (first ? "" : " &middot; ") << htmlText(label) << ": <a href=\""
         << htmlText(urlPath(file.get<std::string>())) << "\">" << htmlText(file.get<std::string>()) << "</a>";
    first = false;
  }
  html << "</p>\n";
  return html.str();
}

}  // namespace

size_t writeCheckIndex(const std::filesystem::path& folder, const nlohmann::ordered_json& report,
                       const std::string& approve) {
  const nlohmann::ordered_json results = report.value("results", nlohmann::ordered_json::array());
  size_t failures = 0, warnings = 0;
  for (const auto& r : results) {
    failures += !r.value("pass", false);
    warnings += text(r, "verdict") == "warn";
  }
  std::ostringstream html;
  html
      << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>texfilter check: " << failures
      << " failure(s)</title>\n<style>\nbody { font-family: sans-serif; background: #161618; "
      << "color: #ddd; margin: 1.5em; }\nimg { max-width: 100%; image-rendering: pixelated; border: 1px solid #444; }\n"
      << "a { color: #8cf; }\ncode { color: #fc8; }\nsection { margin-bottom: 2.5em; }\n"
      << "table { border-collapse: collapse; }\ntd, th { padding: 0.2em 0.8em; text-align: right; }\n"
      << "td:nth-child(-n+2), th:nth-child(-n+2) { text-align: left; }\n.pass { color: #8c8; }\n"
      << ".warn { color: #fc6; }\n.fail { color: #f77; font-weight: bold; }\n</style>\n</head>\n<body>\n"
      << "<h1>texfilter check: " << results.size() << " result(s), " << failures << " failure(s), " << warnings
      << " warning(s)</h1>\n<p>This run only: ";
  const nlohmann::ordered_json run = report.value("run", nlohmann::ordered_json::object());
  html << "<code>" << htmlText(text(run, "command")) << "</code> on " << htmlText(text(run, "device")) << ", "
       << htmlText(text(run, "date")) << ". A difference is the largest channel difference of a pixel in 8-bit "
       << "steps.</p>\n<table>\n<tr><th>scene</th><th>mode</th><th>result</th><th>max</th><th>beyond</th>"
       << "<th>beyond %</th><th>outside [0, 1]</th><th>NaN/Inf</th></tr>\n";
  for (nlohmann::ordered_json r : results) {
    if (r.value("fraction", nlohmann::ordered_json()).is_number()) r["percent"] = 100.0 * r["fraction"].get<double>();
    const std::string verdict = text(r, "verdict");
    const std::string css = verdict == "pass" ? "pass" : verdict == "warn" ? "warn" : "fail";
    const std::string id = text(r, "scene") + "-" + text(r, "mode");
    html << "<tr><td>" << htmlText(text(r, "scene")) << "</td><td>" << htmlText(text(r, "mode")) << "</td><td class=\""
         << css << "\">"
         << (verdict == "pass" ? "pass" : "<a href=\"#" + htmlText(urlPath(id)) + "\">" + htmlText(verdict) + "</a>")
         << "</td><td>" << number(r, "max_difference", "%.0f") << "</td><td>" << number(r, "beyond", "%.0f")
         << "</td><td>" << number(r, "percent", "%.4f") << "</td><td>" << number(r, "out_of_range_pixels", "%.0f")
         << "</td><td>" << number(r, "non_finite_pixels", "%.0f") << "</td></tr>\n";
  }
  html << "</table>\n";
  if (failures)
    html << "<p>If the new images are right, approve them (this rewrites the goldens):<br><code>" << htmlText(approve)
         << "</code></p>\n";
  for (const auto& r : results) {
    const std::string verdict = text(r, "verdict");
    if (verdict == "pass") continue;
    html << "<section id=\"" << htmlText(urlPath(text(r, "scene") + "-" + text(r, "mode"))) << "\">\n<h2>"
         << htmlText(text(r, "scene")) << " &mdash; " << htmlText(text(r, "mode")) << ": " << htmlText(verdict)
         << "</h2>\n<p>" << htmlText(text(r, "message")) << "</p>\n";
    if (std::string worst = text(r, "worst_pixel"); !worst.empty())
      html << "<p><code>" << htmlText(worst) << "</code> (expected first, as idiff is given the golden first)</p>\n";
    html << imageLinks(folder, r) << "</section>\n";
  }
  html << "<p>Written by " << htmlText(softwareName()) << ".</p>\n</body>\n</html>\n";
  writeTextAtomically(folder / kFailureIndexName, html.str());
  return failures;
}

}  // namespace tf
