// `texfilter render SCENE...`: renders each scene with each of its filter modes into PNG (and
// optionally EXR) files.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/global_options.h"

namespace tf {

// Adds the subcommand; the returned function runs it and gives the exit code.
std::function<int()> addRenderCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
