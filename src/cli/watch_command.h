// `texfilter watch SCENE -o DIR`: hot reload without a window. Renders the scene's images into
// DIR, then re-renders them on every change to a shader or the scene and prints one line per
// reload (ok with its time, or the error while the last good images stay).
#pragma once

#include <CLI/CLI.hpp>

#include "cli/global_options.h"

namespace tf {

// Adds the subcommand; the returned function runs it and gives the exit code.
std::function<int()> addWatchCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
