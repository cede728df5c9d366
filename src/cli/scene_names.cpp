// Output-path checks of scene names.
#include "cli/scene_names.h"

#include <map>

#include "core/errors.h"
#include "scene/scene_parser.h"

namespace tf {

void checkSceneNamesForOutput(const std::vector<SceneDesc>& scenes) {
  std::map<std::string, const SceneDesc*> seen;
  for (const SceneDesc& scene : scenes) {
    if (scene.name.empty() || scene.name == "." || scene.name == ".." || scene.name.find('/') != std::string::npos)
      throw InputError(scene.file.string() + ": the scene's name (the file name without .json) is '" + scene.name +
                       "', which cannot name output files or a golden folder; rename the file");
    auto [it, inserted] = seen.emplace(scene.name, &scene);
    if (!inserted)
      throw InputError(scene.file.string() + ": has the same name '" + scene.name +
                       "' (the file name without .json) as " + it->second->file.string() +
                       "; its images would overwrite that scene's (rename one of the files)");
  }
}

std::vector<SceneDesc> loadScenesForOutput(const std::vector<std::string>& files, const SceneOverrides& overrides) {
  std::vector<SceneDesc> scenes;
  for (const auto& file : files) scenes.push_back(applyOverrides(loadSceneFile(file), overrides));
  checkSceneNamesForOutput(scenes);
  return scenes;
}

}  // namespace tf
