// `texfilter mips IMAGE -o OUT.tif|OUT.exr`: builds an image's mip chain on the device with the
// compute shaders and writes every level into one multi-level file.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/global_options.h"

namespace tf {

// Adds the subcommand; the returned function runs it and gives the exit code.
std::function<int()> addMipsCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
