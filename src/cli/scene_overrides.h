// Command-line overrides of a scene (--filter, --size, --interp) and the filter list they yield.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "scene/filter_registry.h"
#include "scene/scene.h"

namespace tf {

struct SceneOverrides {
  std::vector<std::string> filters;  // empty: the scene's own list
  std::string size;                  // "WxH"
  std::string interpolation;         // "perspective" | "affine"
  std::string derivatives;           // "screen" | "analytic"
};

void addOverrideOptions(CLI::App& cmd, SceneOverrides& overrides);
// The required positional `scenes` argument (scene files) of the commands that take several.
void addSceneFilesArgument(CLI::App& cmd, std::vector<std::string>& files);

// Applies the overrides; throws InputError naming the option on a bad value.
SceneDesc applyOverrides(SceneDesc scene, const SceneOverrides& overrides);

}  // namespace tf
