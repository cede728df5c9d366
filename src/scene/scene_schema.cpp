// The scene file JSON Schema, one definition per object of the key table.
#include "scene/scene_schema.h"

#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "scene/filter_registry.h"
#include "scene/scene.h"
#include "scene/scene_keys.h"
#include "scene/scene_names.h"

namespace tf {

namespace {

using json = nlohmann::json;

template <typename T, size_t N>
json names(const Named<T> (&table)[N]) {
  json list = json::array();
  for (const auto& entry : table) list.push_back(std::string(entry.name));
  return {{"enum", list}};
}

json ref(SceneObject object) { return {{"$ref", "#/definitions/" + std::string(sceneObjectName(object))}}; }
json integer(int64_t lo, int64_t hi) { return {{"type", "integer"}, {"minimum", lo}, {"maximum", hi}}; }
json number() { return {{"type", "number"}}; }
json numberIn(double lo, double hi) { return {{"type", "number"}, {"minimum", lo}, {"maximum", hi}}; }
json positive() { return {{"type", "number"}, {"exclusiveMinimum", 0}}; }
json nonNegative() { return {{"type", "number"}, {"minimum", 0}}; }
json arrayOf(json item, size_t lo, size_t hi) {
  return {{"type", "array"}, {"items", std::move(item)}, {"minItems", lo}, {"maxItems", hi}};
}
json vec3() { return arrayOf(number(), 3, 3); }
json color(bool alpha) { return arrayOf(nonNegative(), 3, alpha ? 4 : 3); }
json withText(json schema, const std::string& description) {
  schema["description"] = description;
  return schema;
}

// Each object's properties. Every key of the key table must be here, and nothing else.
std::map<std::string, json> propertiesOf(SceneObject object) {
  const int64_t size = kMaxImageSize;
  switch (object) {
    case SceneObject::Root:
      return {
          {"description", {{"type", "string"}, {"maxLength", int64_t(kMaxDescriptionBytes)}}},  // bytes in the parser
          {"image", ref(SceneObject::Image)},
          {"camera", ref(SceneObject::Camera)},
          {"background", color(true)},
          {"interpolation", names(kInterpolations)},
          {"derivatives", names(kDerivativeSources)},
          {"shading", ref(SceneObject::Shading)},
          {"sampler", ref(SceneObject::Sampler)},
          {"textures",
           {{"type", "object"},
            {"minProperties", 1},
            {"maxProperties", kMaxTextures},
            {"propertyNames", {{"pattern", "^[A-Za-z0-9_.-]{1,64}$"}}},
            {"additionalProperties", {{"$ref", "#/definitions/texture"}}}}},
          {"objects", arrayOf(ref(SceneObject::Object), 1, kMaxObjects)},
          {"filter_modes", withText({{"type", "object"},
                                     {"maxProperties", kMaxDeclaredFilterModes},
                                     {"propertyNames", {{"pattern", kDeclaredFilterNamePattern}}},
                                     {"additionalProperties", ref(SceneObject::FilterModeDecl)}},
                                    "the scene's own filter modes (GLSL files), by name (docs/writing-a-filter.md)")},
          {"filters",
           withText({{"type", "array"}, {"items", {{"type", "string"}}}, {"minItems", 1}, {"uniqueItems", true}},
                    "filter mode names: " + describeFilterModes())},
          {"bench", ref(SceneObject::Bench)}};
    case SceneObject::Image: return {{"width", integer(1, size)}, {"height", integer(1, size)}};
    case SceneObject::Camera:
      return {{"position", vec3()}, {"target", vec3()},
              {"up", vec3()},       {"fov_y", {{"type", "number"}, {"exclusiveMinimum", 0}, {"exclusiveMaximum", 180}}},
              {"near", positive()}, {"far", number()}};
    case SceneObject::Shading:
      return {{"model", names(kShadingModels)},
              {"light_direction", vec3()},
              {"light_color", color(false)},
              {"ambient", numberIn(0, 1)}};
    case SceneObject::Sampler:
      return {{"wrap", {{"anyOf", {names(kWrapModes), arrayOf(names(kWrapModes), 1, 3)}}}},
              {"max_anisotropy", numberIn(1, 16)},
              {"lod_bias", number()},
              {"min_lod", nonNegative()},
              {"max_lod", nonNegative()},
              {"border_color", names(kBorderColors)}};
    case SceneObject::ProceduralTexture:
      return {{"type", {{"const", "procedural"}}},
              {"pattern", names(kPatterns)},
              {"size", arrayOf(integer(1, size), 1, 3)},
              {"dimension", integer(1, 3)},
              {"color_space", names(kColorSpaces)},
              {"format", names(kFormats)},
              {"cells", integer(1, 65536)},
              {"line_width", {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 1}}},
              {"frequency", positive()},
              {"octaves", integer(1, 16)},
              {"seed", integer(0, std::numeric_limits<uint32_t>::max())},
              {"color_a", color(true)},
              {"color_b", color(true)},
              {"stops", arrayOf(ref(SceneObject::RampStop), 2, 256)},
              {"reaction_diffusion", ref(SceneObject::ReactionDiffusion)}};
    case SceneObject::FileTexture:
      return {{"type", {{"const", "file"}}},
              {"path", withText({{"type", "string"}, {"minLength", 1}}, "image file, relative to the scene file")},
              {"color_space", names(kColorSpaces)},
              {"dimension", integer(1, 2)},
              {"format", names(kFormats)},
              {"sanitize", {{"type", "boolean"}}}};
    case SceneObject::RampStop: return {{"position", numberIn(0, 1)}, {"color", color(true)}};
    case SceneObject::ReactionDiffusion:
      return {{"steps", integer(0, 100000)},
              {"feed", numberIn(0, 1)},
              {"kill", numberIn(0, 1)},
              {"diffusion", arrayOf(numberIn(0, 1), 2, 2)},
              {"time_step", {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 1}}},
              {"spots", integer(1, 256)},
              {"spot_radius", {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 0.5}}}};
    case SceneObject::Object:
      return {{"shape", names(kShapes)},
              {"texture", withText({{"type", "string"}}, "the name of a texture in \"textures\"")},
              {"transform", ref(SceneObject::Transform)},
              {"uv_scale", {{"anyOf", {number(), arrayOf(number(), 2, 3)}}}},
              {"uv_offset", arrayOf(number(), 2, 3)},
              {"segments", integer(3, kMaxSegments)},
              {"rings", integer(2, kMaxSegments)}};
    case SceneObject::Transform:
      return {{"translate", vec3()},
              {"rotate", vec3()},
              {"scale", {{"anyOf", {positive(), arrayOf(nonNegative(), 3, 3)}}}}};
    case SceneObject::Bench:
      return {{"max_rmse", {{"anyOf", {positive(), {{"type", "object"}, {"additionalProperties", positive()}}}}}},
              {"reference_samples", integer(1, 65025)},
              {"reference_density", numberIn(0.0625, 64)},
              {"reference_max_axis", integer(1, 4095)}};
    case SceneObject::FilterModeDecl:
      return {
          {"shader", withText({{"type", "string"}, {"pattern", "\\.frag$"}},
                              "the filter's fragment shader (GLSL, a .frag file), relative to the scene file")},
          {"needs", withText(arrayOf({{"enum", {"mip_chain", "sat"}}}, 0, 2), "what the filter reads besides level 0")},
          {"two_dimensional_only", {{"type", "boolean"}}},
          {"compare_with", withText({{"type", "string"}}, "a hardware mode (hw-*) for `texfilter compare`")},
          {"min_psnr_db", withText({{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 200}},
                                   "judge the comparison by PSNR instead of the conformance bound")},
          {"max_rmse", positive()},
          {"description", {{"type", "string"}, {"maxLength", 200}}}};
  }
  return {};
}

std::vector<std::string> requiredOf(SceneObject object) {
  switch (object) {
    case SceneObject::Root: return {"textures", "objects", "filters"};
    case SceneObject::ProceduralTexture: return {"size"};
    case SceneObject::FileTexture: return {"type", "path"};
    case SceneObject::RampStop: return {"position", "color"};
    case SceneObject::Object: return {"shape", "texture"};
    case SceneObject::FilterModeDecl: return {"shader"};
    default: return {};
  }
}

json objectSchema(SceneObject object) {
  std::map<std::string, json> properties = propertiesOf(object);
  const KeyList& keys = sceneKeys(object);
  const std::string name(sceneObjectName(object));
  json ordered = json::object();
  for (auto key : keys) {
    auto it = properties.find(std::string(key));
    if (it == properties.end())
      throw std::logic_error("scene schema: " + name + "." + std::string(key) + " has no schema");
    ordered[it->first] = it->second;
    properties.erase(it);
  }
  if (!properties.empty())
    throw std::logic_error("scene schema: " + name + "." + properties.begin()->first + " is not a parser key");
  json schema = {{"type", "object"}, {"properties", ordered}, {"additionalProperties", false}};
  if (auto required = requiredOf(object); !required.empty()) schema["required"] = required;
  return schema;
}

}  // namespace

json sceneSchema() {
  json definitions = json::object();
  for (SceneObject object : kSceneObjects)
    if (object != SceneObject::Root) definitions[std::string(sceneObjectName(object))] = objectSchema(object);
  // A texture is a file texture when its "type" says so, else procedural (the default type).
  definitions["texture"] = {
      {"if", {{"type", "object"}, {"required", {"type"}}, {"properties", {{"type", {{"const", "file"}}}}}}},
      {"then", ref(SceneObject::FileTexture)},
      {"else", ref(SceneObject::ProceduralTexture)}};
  json schema = objectSchema(SceneObject::Root);
  schema["properties"][std::string(kSchemaKey)] = {{"type", "string"}, {"description", "this file's JSON Schema"}};
  json root = {{"$schema", "http://json-schema.org/draft-07/schema#"},
               {"title", "texfilter scene"},
               {"description",
                "A texfilter scene file (scenes/README.md). Made by `texfilter schema` from the parser's tables."}};
  root.update(schema);
  root["definitions"] = definitions;
  return root;
}

}  // namespace tf
