// Reading and validating scene files (the format is documented in scenes/README.md).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace tf {

// Reads and validates a scene file. Throws InputError whose message is one line:
// "<file>: <json.path>: <what was expected / what is wrong>" (file-level problems such as a
// missing or empty file read "<file>: <what is wrong>").
SceneDesc loadSceneFile(const std::filesystem::path& file);

// Parses and validates scene text as if read from `file` (which need not exist; file textures
// are resolved against its folder). For the fuzzer and tests; same errors as loadSceneFile.
SceneDesc parseSceneText(const std::string& text, const std::filesystem::path& file);

// Validates an already parsed scene. `file` names the scene in messages, gives the scene its name
// (the file stem) and is the folder that file textures' paths are relative to.
SceneDesc parseScene(const nlohmann::json& root, const std::filesystem::path& file);

}  // namespace tf
