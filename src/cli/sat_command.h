// `texfilter sat IMAGE -o OUT.exr`: builds an image's summed-area table on the device and writes
// it for inspection (optionally timing the build against its copy floor), and
// `texfilter sat-accuracy`: the numerical-stability tables of the SAT encodings.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/global_options.h"

namespace tf {

// Adds both subcommands; the returned function runs the one given (call it when
// app.got_subcommand("sat") or ("sat-accuracy")) and gives the exit code.
std::function<int()> addSatCommands(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
