// The manual page (texfilter.1) and the bash completion script, both generated from the
// program's own command and option definitions (CLI11's tree), so that neither can drift from
// the options the program takes. The build writes them with the hidden commands `man-page` and
// `completion`, and `cmake --install` installs them.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace tf {

// troff (man(7) macros): NAME, SYNOPSIS, DESCRIPTION, GLOBAL OPTIONS, a section per command with
// its options, EXIT STATUS, FILES, SEE ALSO.
std::string manualPage(const CLI::App& app);

// A bash completion function for `texfilter`: commands, each command's options, the filter mode
// names after --filter and --focus (comma-separated lists too), folders after options that take
// one, scene files (*.json) elsewhere.
std::string bashCompletion(const CLI::App& app);

// Adds the hidden `man-page` and `completion` commands; the function runs whichever was chosen
// (it is given the whole app, complete by then).
std::function<int()> addGeneratedDocsCommands(CLI::App& app);

}  // namespace tf
