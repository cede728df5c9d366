// `texfilter view SCENE`: the interactive viewer (src/view/) with hot reload of shaders and the
// scene; --frames/--resize-test/--keys make it scriptable for tests under Xvfb.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/global_options.h"

namespace tf {

// Adds the subcommand; the returned function runs it and gives the exit code.
std::function<int()> addViewCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
