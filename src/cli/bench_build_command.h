// `texfilter bench-build [--sizes 1024,2048,4096] [--runs N] [-o DIR]`: times the compute mip
// chain against the vkCmdBlitImage chain, the CPU reference and its copy floor (and the
// summed-area table against its floor); prints a Markdown table and writes DIR/bench_build.md
// and DIR/bench_build.json.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/global_options.h"

namespace tf {

// Adds the subcommand; the returned function runs it and gives the exit code.
std::function<int()> addBenchBuildCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
