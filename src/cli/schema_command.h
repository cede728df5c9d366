// `texfilter schema [-o FILE]`: the JSON Schema of scene files (scene/scene_schema.h), on stdout
// or into FILE.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace tf {

// Adds the subcommand; the returned function runs it and gives the exit code.
std::function<int()> addSchemaCommand(CLI::App& app);

}  // namespace tf
