// index.html over a check output folder's failure records.
#include "eval/failure_index.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "eval/image_writer.h"
#include "eval/run_info.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string text(const nlohmann::json& record, const char* key) {
  auto it = record.find(key);
  return it != record.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// A link (and, for the side-by-side picture, the picture itself) to a file beside the index, when
// the record names one that exists.
std::string imageLinks(const fs::path& folder, const nlohmann::json& record) {
  std::ostringstream html;
  auto images = record.find("images");
  if (images == record.end() || !images->is_object()) return "";
  std::string side = images->value("side_by_side", std::string());
  if (!side.empty() && fs::exists(folder / side))
    html << "<p><a href=\"" << htmlEscaped(side) << "\"><img src=\"" << htmlEscaped(side)
         << "\" alt=\"expected | actual | difference\"></a></p>\n";
  html << "<p>";
  bool first = true;
  for (const auto& [label, file] : images->items()) {
    if (!file.is_string() || !fs::exists(folder / file.get<std::string>())) continue;
    html << (first ? "" : " &middot; ") << htmlEscaped(label) << ": <a href=\"" << htmlEscaped(file.get<std::string>())
         << "\">" << htmlEscaped(file.get<std::string>()) << "</a>";
    first = false;
  }
  html << "</p>\n";
  return html.str();
}

}  // namespace

std::string htmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

size_t writeFailureIndex(const fs::path& folder) {
  std::vector<fs::path> records;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && endsWith(entry.path().filename().string(), kFailureRecordSuffix))
      records.push_back(entry.path());
  std::sort(records.begin(), records.end());
  const fs::path index = folder / kFailureIndexName;
  if (records.empty() && !fs::exists(index, ec)) return 0;

  std::ostringstream html;
  html
      << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>texfilter check: "
      << records.size() << " failure(s)</title>\n<style>\nbody { font-family: sans-serif; background: #161618; "
      << "color: #ddd; margin: 1.5em; }\nimg { max-width: 100%; image-rendering: pixelated; border: 1px solid #444; }\n"
      << "a { color: #8cf; }\ncode { color: #fc8; }\nsection { margin-bottom: 2.5em; }\n</style>\n</head>\n<body>\n"
      << "<h1>texfilter check: " << records.size() << " failure(s)</h1>\n"
      << "<p>Each failing image: expected (the golden) | actual | the largest channel difference per pixel "
      << "(viridis over 0 to the largest difference; the colour bar's white mark is the tolerance); magenta "
      << "outlines the pixels beyond the tolerance. Written by " << htmlEscaped(softwareName()) << " on "
      << htmlEscaped(utcDateNow()) << ".</p>\n";
  if (records.empty()) html << "<p>No failures are recorded in this folder.</p>\n";
  for (const fs::path& file : records) {
    nlohmann::json record;
    try {
      std::ifstream in(file);
      record = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      html << "<section><h2>" << htmlEscaped(file.filename().string()) << "</h2><p>unreadable record</p></section>\n";
      continue;
    }
    html << "<section id=\"" << htmlEscaped(text(record, "scene") + "-" + text(record, "mode")) << "\">\n<h2>"
         << htmlEscaped(text(record, "scene")) << " &mdash; " << htmlEscaped(text(record, "mode")) << "</h2>\n<p>"
         << htmlEscaped(text(record, "message")) << "</p>\n";
    if (std::string worst = text(record, "worst_pixel_line"); !worst.empty())
      html << "<p><code>" << htmlEscaped(worst) << "</code></p>\n";
    html << imageLinks(folder, record);
    auto run = record.find("run");
    if (run != record.end() && run->is_object() && run->value("command", nlohmann::json()).is_string())
      html << "<p>Rerun: <code>" << htmlEscaped(run->value("command", std::string())) << "</code></p>\n";
    html << "<p>Record: <a href=\"" << htmlEscaped(file.filename().string()) << "\">"
         << htmlEscaped(file.filename().string()) << "</a></p>\n</section>\n";
  }
  html << "</body>\n</html>\n";
  writeTextAtomically(index, html.str());
  return records.size();
}

}  // namespace tf
