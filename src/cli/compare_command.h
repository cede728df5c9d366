// `texfilter compare SCENE...`: custom modes against their hardware twins (see eval/compare.h).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

#include "cli/global_options.h"

namespace tf {

std::function<int()> addCompareCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
