// Scene names (a scene file's name without .json) become parts of output paths: DIR/<scene>-<mode>.png
// for render, compare, bench and watch, and GOLDEN/<scene>/<mode>.png for check. They are checked
// once, before anything is written, so no image lands outside its folder or over another scene's.
#pragma once

#include <string>
#include <vector>

#include "cli/scene_overrides.h"
#include "scene/scene.h"

namespace tf {

// InputError (exit 2) naming the file when a scene's name is "." or ".." (files named `..json` and
// `...json`: GOLDEN/<name> would be GOLDEN itself or its parent), or when two scenes share a name
// (a/x.json and b/x.json: the second's images would overwrite the first's), naming both files.
void checkSceneNamesForOutput(const std::vector<SceneDesc>& scenes);

// The scene files of render, compare, bench and check, loaded with the overrides applied and their
// names checked (checkSceneNamesForOutput).
std::vector<SceneDesc> loadScenesForOutput(const std::vector<std::string>& files, const SceneOverrides& overrides);

}  // namespace tf
