// `texfilter check SCENE... --golden DIR [--update]`: renders each scene with each of its modes
// and compares the images with approved PNGs, DIR/<scene>/<mode>.png, within the tolerance in
// DIR/<scene>/tolerance.json (eval/golden.h). Exit 1 when an image falls outside it; --update
// approves the current images instead.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

#include "cli/global_options.h"

namespace tf {

std::function<int()> addCheckCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace tf
