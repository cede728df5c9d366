// A JSON Schema (draft-07) of scene files, made from the parser's key table (scene_keys.h) and
// name tables (scene_names.h), for editors' completion and inline errors. It checks keys, types,
// ranges and names; the parser's checks that relate fields (a camera looking along its up vector,
// a ramp without stops) are the parser's alone. `texfilter schema` prints it; the install ships it
// as share/texfilter/scene.schema.json.
#pragma once

#include <nlohmann/json.hpp>

namespace tf {

// Throws std::logic_error when the key table has a key the schema does not describe, or the
// other way round (so the test that builds it fails).
nlohmann::json sceneSchema();

}  // namespace tf
