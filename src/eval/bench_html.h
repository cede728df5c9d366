// report.html of `texfilter bench`: the run facts, the summary and "which filter" tables, the
// error-against-time plot, and per scene its mode table with the error pictures and crops. One
// self-contained page: styles inline, images beside it by relative links, nothing from a network.
#pragma once

#include <string>
#include <vector>

#include "eval/bench_report.h"

namespace tf {

std::string benchHtml(const std::vector<SceneBench>& scenes, const BenchRunInfo& info);

}  // namespace tf
