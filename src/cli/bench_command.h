// `texfilter bench SCENE... [-o DIR]`: every mode's error against the ground truth next to its
// cost, with the OpenImageIO CPU peer (see eval/filter_bench.h, eval/bench_report.h).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

#include "cli/global_options.h"

namespace tf {

std::function<int()> addBenchCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
