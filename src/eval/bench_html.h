// report.html of `texfilter bench`: the run facts, the summary and "which filter" tables, the
// error-against-time plot, and per scene its mode table with the error pictures and crops. One
// self-contained page: styles inline, images beside it by relative links, nothing from a network.
#pragma once

#include <string>
#include <vector>

#include "eval/bench_report.h"

namespace tf {

std::string benchHtml(const std::vector<SceneBench>& scenes, const BenchRunInfo& info);

// Text made safe for HTML element content and quoted attribute values.
std::string htmlEscape(const std::string& text);
// A relative path as a URL: each byte but unreserved ones and '/' percent-encoded.
std::string urlPath(const std::string& path);

}  // namespace tf
