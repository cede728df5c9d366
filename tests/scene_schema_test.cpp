// The scene files' JSON Schema (`texfilter schema`) against the parser: the same keys at every
// object, every scene of scenes/ valid under both, an unknown key at any object rejected by both,
// the same verdict at the edges of every number's range (the schema checked by
// python3-jsonschema, a real validator), and "$schema" accepted.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "core/errors.h"
#include "scene/scene_keys.h"
#include "scene/scene_parser.h"
#include "scene/scene_schema.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A scene with every kind of object the parser knows.
const char* kEveryObject = R"({
  "description": "every object", "image": {"width": 32, "height": 24},
  "camera": {"position": [0, 1, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 50, "near": 0.1, "far": 50},
  "background": [0.1, 0.2, 0.3, 1], "interpolation": "affine", "derivatives": "analytic",
  "shading": {"model": "lambert", "light_direction": [0, -1, 0], "light_color": [1, 1, 1], "ambient": 0.2},
  "sampler": {"wrap": ["repeat", "clamp_to_border"], "max_anisotropy": 8, "lod_bias": 0.5, "min_lod": 0,
              "max_lod": 8, "border_color": "opaque_white"},
  "textures": {
    "ramp": {"type": "procedural", "pattern": "ramp", "size": [64], "format": "rgba16", "color_space": "linear",
             "stops": [{"position": 0, "color": [0, 0, 0]}, {"position": 1, "color": [1, 1, 1, 1]}]},
    "rd": {"pattern": "reaction_diffusion", "size": [32, 32], "seed": 3,
           "reaction_diffusion": {"steps": 10, "feed": 0.05, "kill": 0.06, "diffusion": [0.2, 0.1],
                                  "time_step": 1, "spots": 2, "spot_radius": 0.1}},
    "img": {"type": "file", "path": "image.png", "color_space": "srgb", "sanitize": true}
  },
  "objects": [{"shape": "sphere", "texture": "rd", "transform": {"translate": [0, 0, 0], "rotate": [0, 30, 0],
               "scale": [1, 2, 1]}, "uv_scale": [2, 2], "uv_offset": [0.5, 0.5], "segments": 16, "rings": 8},
              {"shape": "quad", "texture": "img", "uv_scale": 2}],
  "filters": ["hw-trilinear", "aniso-4"],
  "bench": {"max_rmse": {"default": 0.1, "aniso-4": 0.05}, "reference_samples": 16, "reference_density": 2,
            "reference_max_axis": 16}
})";

// JSON pointers of one object of each kind in kEveryObject.
const std::vector<std::pair<SceneObject, std::string>> kObjectPointers = {
    {SceneObject::Root, ""},
    {SceneObject::Image, "/image"},
    {SceneObject::Camera, "/camera"},
    {SceneObject::Shading, "/shading"},
    {SceneObject::Sampler, "/sampler"},
    {SceneObject::ProceduralTexture, "/textures/ramp"},
    {SceneObject::RampStop, "/textures/ramp/stops/0"},
    {SceneObject::ReactionDiffusion, "/textures/rd/reaction_diffusion"},
    {SceneObject::FileTexture, "/textures/img"},
    {SceneObject::Object, "/objects/0"},
    {SceneObject::Transform, "/objects/0/transform"},
    {SceneObject::Bench, "/bench"},
};

// Validates each file against the schema with python3-jsonschema; one "ok" or "invalid" per file.
std::map<std::string, std::string> validate(const fs::path& schema, const std::vector<fs::path>& files,
                                            const TempDir& dir) {
  auto script = dir.write("validate.py", R"(import json, sys
import jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)
for name in sys.argv[2:]:
    errors = list(validator.iter_errors(json.load(open(name))))
    print(name + "\t" + ("ok" if not errors else "invalid: " + errors[0].message))
)");
  std::string command = "/usr/bin/python3 '" + script.string() + "' '" + schema.string() + "'";
  for (const auto& file : files) command += " '" + file.string() + "'";
  std::map<std::string, std::string> result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char line[4096];
  std::string all;
  while (std::fgets(line, sizeof(line), pipe)) {
    std::string text(line);
    all += text;
    auto tab = text.find('\t');
    if (tab != std::string::npos) result[text.substr(0, tab)] = text.substr(tab + 1, text.size() - tab - 2);
  }
  int status = ::pclose(pipe);
  if (status != 0) ADD_FAILURE() << "python3-jsonschema failed (tools/deps.sh installs it):\n" << all;
  return result;
}

class SceneSchemaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    schema_ = dir_.write("scene.schema.json", sceneSchema().dump(2));
    dir_.write("image.png", "not decoded by the parser");
  }
  TempDir dir_;
  fs::path schema_;
};

TEST(SceneSchema, EachObjectHasExactlyTheParsersKeys) {
  json schema = sceneSchema();
  for (SceneObject object : kSceneObjects) {
    const json& definition =
        object == SceneObject::Root ? schema : schema["definitions"][std::string(sceneObjectName(object))];
    std::set<std::string> properties, keys;
    for (const auto& item : definition["properties"].items()) properties.insert(item.key());
    for (auto key : sceneKeys(object)) keys.insert(std::string(key));
    if (object == SceneObject::Root) keys.insert(std::string(kSchemaKey));
    EXPECT_EQ(properties, keys) << sceneObjectName(object);
    EXPECT_EQ(definition["additionalProperties"], false) << sceneObjectName(object);
  }
}

TEST_F(SceneSchemaTest, EveryRepositorySceneIsValidForBoth) {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(TEXFILTER_SOURCE_DIR) / "scenes"))
    if (entry.path().extension() == ".json") scenes.push_back(entry.path());
  ASSERT_GT(scenes.size(), 20u);
  auto verdicts = validate(schema_, scenes, dir_);
  for (const auto& scene : scenes) {
    EXPECT_EQ(verdicts[scene.string()], "ok") << scene;
    EXPECT_NO_THROW(loadSceneFile(scene)) << scene;
  }
}

// The schema is not merely permissive: an unknown key at each object fails it, as it fails the parser.
TEST_F(SceneSchemaTest, AnUnknownKeyAtAnyObjectFailsBoth) {
  json base = json::parse(kEveryObject);
  std::vector<fs::path> files = {dir_.write("base.json", base.dump())};
  for (const auto& [object, pointer] : kObjectPointers) {
    json variant = base;
    variant[json::json_pointer(pointer)]["bogus_key"] = 1;
    files.push_back(dir_.write(std::string(sceneObjectName(object)) + ".json", variant.dump()));
  }
  auto verdicts = validate(schema_, files, dir_);
  ASSERT_EQ(verdicts[files[0].string()], "ok");
  EXPECT_NO_THROW(loadSceneFile(files[0]));
  for (size_t i = 1; i < files.size(); ++i) {
    EXPECT_NE(verdicts[files[i].string()].find("bogus_key"), std::string::npos)
        << files[i] << ": " << verdicts[files[i].string()];
    try {
      loadSceneFile(files[i]);
      ADD_FAILURE() << files[i] << ": the parser accepted an unknown key";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bogus_key: unknown key"), std::string::npos) << e.what();
    }
  }
}

// At the edges of each number's range the parser and the schema give the same verdict: a value
// one accepts and the other refuses would let a scene pass an editor's check and fail to load.
TEST_F(SceneSchemaTest, TheParserAndTheSchemaAgreeAtTheEdgesOfEveryRange) {
  json base = json::parse(kEveryObject);
  base["filter_modes"] = {{"mine", {{"shader", "mine.frag"}, {"compare_with", "hw-trilinear"}, {"min_psnr_db", 20}}}};
  dir_.write("mine.frag", "#version 460\n");
  const std::vector<std::pair<std::string, std::vector<double>>> edges = {
      {"/image/width", {0, 1}},
      {"/camera/fov_y", {0, 0.001, 179.999, 180}},
      {"/camera/near", {0, 0.001}},
      {"/shading/ambient", {-0.001, 0, 1, 1.001}},
      {"/sampler/max_anisotropy", {0.999, 1, 16, 16.001}},
      {"/sampler/min_lod", {-0.001, 0}},
      {"/sampler/max_lod", {-0.001, 0}},
      {"/textures/ramp/stops/0/position", {-0.001, 0, 1, 1.001}},
      {"/textures/rd/reaction_diffusion/feed", {-0.001, 0, 1, 1.001}},
      {"/textures/rd/reaction_diffusion/kill", {-0.001, 0, 1, 1.001}},
      {"/textures/rd/reaction_diffusion/diffusion/0", {-0.001, 0, 1, 1.001}},
      {"/textures/rd/reaction_diffusion/time_step", {0, 0.001, 1, 1.001}},
      {"/textures/rd/reaction_diffusion/spot_radius", {0, 0.001, 0.5, 0.501}},
      {"/textures/rd/reaction_diffusion/steps", {-1, 0, 100000, 100001}},
      {"/textures/rd/reaction_diffusion/spots", {0, 1, 256, 257}},
      {"/objects/0/segments", {2, 3}},
      {"/objects/0/rings", {1, 2}},
      {"/objects/0/transform/scale/0", {-0.001, 0}},
      {"/bench/max_rmse/default", {0, 0.001}},
      {"/bench/reference_samples", {0, 1, 65025, 65026}},
      {"/bench/reference_density", {0.0624, 0.0625, 64, 64.001}},
      {"/bench/reference_max_axis", {0, 1, 4095, 4096}},
      {"/filter_modes/mine/min_psnr_db", {0, 0.001, 200, 200.001}},
  };
  std::vector<fs::path> files;
  std::vector<std::string> what;
  for (const auto& [pointer, values] : edges)
    for (double value : values) {
      json variant = base;
      variant[json::json_pointer(pointer)] = value;
      what.push_back(pointer + " = " + std::to_string(value));
      files.push_back(dir_.write("edge" + std::to_string(files.size()) + ".json", variant.dump()));
    }
  auto verdicts = validate(schema_, files, dir_);
  for (size_t i = 0; i < files.size(); ++i) {
    bool parser_accepts = true;
    std::string why;
    try {
      loadSceneFile(files[i]);
    } catch (const InputError& e) {
      parser_accepts = false;
      why = e.what();
    }
    const std::string& schema = verdicts[files[i].string()];
    EXPECT_EQ(parser_accepts, schema == "ok") << what[i] << ": schema " << schema << "; parser " << why;
  }
}

// A top-level "$schema" is accepted and ignored (not listed among the allowed keys); elsewhere it is unknown.
TEST_F(SceneSchemaTest, SchemaKeyIsAcceptedAtTheTopOnly) {
  json scene = json::parse(kEveryObject);
  scene["$schema"] = "../share/texfilter/scene.schema.json";
  auto top = dir_.write("top.json", scene.dump());
  scene["camera"]["$schema"] = "x";
  auto nested = dir_.write("nested.json", scene.dump());
  EXPECT_NO_THROW(loadSceneFile(top));
  EXPECT_THROW(loadSceneFile(nested), InputError);
  auto verdicts = validate(schema_, {top, nested}, dir_);
  EXPECT_EQ(verdicts[top.string()], "ok");
  EXPECT_NE(verdicts[nested.string()], "ok");
  json bad_root = json::parse(kEveryObject);
  bad_root["bogus"] = 1;
  try {
    parseScene(bad_root, "x.json");
    ADD_FAILURE() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("$schema"), std::string::npos) << "messages do not list it: " << e.what();
  }
}

TEST(SchemaCommand, PrintsTheSchema) {
  auto r = runCli("schema");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(json::parse(r.output), sceneSchema());
}

}  // namespace
}  // namespace tf::test
