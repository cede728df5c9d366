// The keys each object of a scene file may have, in the order error messages list them: one
// table that both the parser's unknown-key check (scene_parser.cpp) and the JSON Schema
// (scene_schema.h) are made from, so the two cannot disagree about which keys exist.
#pragma once

#include <string_view>
#include <vector>

namespace tf {

enum class SceneObject {
  Root,
  Image,
  Camera,
  Shading,
  Sampler,
  ProceduralTexture,
  FileTexture,
  RampStop,
  ReactionDiffusion,
  Object,
  Transform,
  Bench,
  FilterModeDecl,
};

inline constexpr SceneObject kSceneObjects[] = {
    SceneObject::Root,          SceneObject::Image,     SceneObject::Camera,
    SceneObject::Shading,       SceneObject::Sampler,   SceneObject::ProceduralTexture,
    SceneObject::FileTexture,   SceneObject::RampStop,  SceneObject::ReactionDiffusion,
    SceneObject::Object,        SceneObject::Transform, SceneObject::Bench,
    SceneObject::FilterModeDecl};

using KeyList = std::vector<std::string_view>;

// The keys of `object`, in message order.
const KeyList& sceneKeys(SceneObject object);

// Its name in the schema's definitions ("camera", "procedural_texture", ...).
std::string_view sceneObjectName(SceneObject object);

// A top-level key the parser accepts and ignores (not listed in messages): the file's schema,
// for editors.
inline constexpr std::string_view kSchemaKey = "$schema";

}  // namespace tf
