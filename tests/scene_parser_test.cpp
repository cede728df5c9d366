// Scene file parsing: a valid scene's values and defaults, and one test per class of bad input
// (each asserting an InputError whose one-line message names the file and the JSON path).
#include "scene/scene_parser.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "core/errors.h"
#include "scene/filter_registry.h"
#include "test_util.h"

namespace tf {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A fresh folder per test under the system temp folder, removed afterwards.
class ScenePaths {
 public:
  ScenePaths() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("tf_scene_parser_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(counter++) + "_" + (info ? info->name() : "x"));
    fs::create_directories(dir_);
  }
  ~ScenePaths() {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  const fs::path& dir() const { return dir_; }

  fs::path write(const std::string& name, const std::string& text) const {
    fs::path file = dir_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    return file;
  }

 private:
  fs::path dir_;
};

json minimalScene() {
  return json::parse(R"({
    "textures": {"checker": {"type": "procedural", "pattern": "checkerboard", "size": [64, 64]}},
    "objects": [{"shape": "quad", "texture": "checker"}],
    "filters": ["hw-trilinear"]
  })");
}

// Loads `text` as scene file `name`; expects an InputError naming the file and `path`.
std::string expectError(const std::string& text, const std::string& path, const std::string& name = "bad_scene.json") {
  ScenePaths paths;
  fs::path file = paths.write(name, text);
  try {
    loadSceneFile(file);
  } catch (const InputError& e) {
    std::string message = e.what();
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find(path + ":"), std::string::npos) << "wanted path " << path << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError for " << path << " but the scene loaded";
  return "";
}

std::string expectSceneError(const json& scene, const std::string& path) { return expectError(scene.dump(), path); }

void expectContains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "wanted \"" << part << "\" in: " << message;
}

// The error for the minimal scene with `pointer` (a JSON pointer) set to `value`.
std::string errorWith(const std::string& pointer, const json& value, const std::string& path) {
  json scene = minimalScene();
  scene[json::json_pointer(pointer)] = value;
  return expectSceneError(scene, path);
}

// --------------------------------------------------------------------------------------------
// Valid scenes

TEST(SceneParser, FullSceneParsesEveryField) {
  ScenePaths paths;
  paths.write("textures/brick.png", "not really a png; the parser only checks it can be opened");
  fs::path file = paths.write("full_scene.json", R"({
    "description": "everything",
    "image": {"width": 320, "height": 200},
    "camera": {"position": [1, 2, 3], "target": [0, 0.5, 0], "up": [0, 0, 1], "fov_y": 45,
               "near": 0.5, "far": 50},
    "background": [0.1, 0.2, 0.3],
    "interpolation": "affine",
    "shading": {"model": "lambert", "light_direction": [0, -1, 0], "light_color": [1, 0.5, 0.25],
                "ambient": 0.2},
    "sampler": {"wrap": ["clamp_to_edge", "mirrored_repeat"], "max_anisotropy": 8, "lod_bias": -0.5,
                "min_lod": 1, "max_lod": 6, "border_color": "opaque_white"},
    "textures": {
      "checker": {"type": "procedural", "pattern": "checkerboard", "size": [256, 128],
                  "color_space": "linear", "format": "rgba16f", "cells": 16,
                  "color_a": [1, 0, 0], "color_b": [0, 0, 1, 0.5]},
      "grid": {"pattern": "grid", "size": [64], "dimension": 2, "line_width": 0.1},
      "zone": {"pattern": "zone_plate", "size": [512, 512], "frequency": 0.5},
      "noise": {"pattern": "noise", "size": [32, 32, 32], "octaves": 6, "seed": 4000000000},
      "ramp": {"pattern": "ramp", "size": [256],
               "stops": [{"position": 0, "color": [0, 0, 0]}, {"position": 0.5, "color": [1, 0, 0, 1]},
                         {"position": 0.5, "color": [0, 1, 0]}, {"position": 1, "color": [1, 1, 1]}]},
      "photo": {"type": "file", "path": "textures/brick.png", "color_space": "srgb"}
    },
    "objects": [
      {"shape": "plane", "texture": "checker",
       "transform": {"translate": [0, -1, 0], "rotate": [0, 90, 0], "scale": [10, 1, 10]},
       "uv_scale": [8, 4], "uv_offset": [0.5, 0.25]},
      {"shape": "sphere", "texture": "noise", "transform": {"scale": 2}, "uv_scale": [2, 3, 4],
       "uv_offset": [1, 2, 3], "segments": 64, "rings": 24},
      {"shape": "cylinder", "texture": "ramp", "uv_scale": 3, "segments": 12},
      {"shape": "cube", "texture": "photo"},
      {"shape": "quad", "texture": "zone"}
    ],
    "filters": ["hw-nearest", "hw-aniso", "hw-aniso-4"]
  })");
  SceneDesc scene = loadSceneFile(file);

  EXPECT_EQ(scene.name, "full_scene");
  EXPECT_EQ(scene.file, file);
  EXPECT_EQ(scene.description, "everything");
  EXPECT_EQ(scene.width, 320u);
  EXPECT_EQ(scene.height, 200u);
  EXPECT_EQ(scene.camera.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene.camera.target, glm::vec3(0, 0.5f, 0));
  EXPECT_EQ(scene.camera.up, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(scene.camera.fov_y_degrees, 45.0f);
  EXPECT_FLOAT_EQ(scene.camera.near_plane, 0.5f);
  EXPECT_FLOAT_EQ(scene.camera.far_plane, 50.0f);
  EXPECT_EQ(scene.background, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
  EXPECT_EQ(scene.interpolation, Interpolation::Affine);
  EXPECT_EQ(scene.shading.model, ShadingModel::Lambert);
  EXPECT_EQ(scene.shading.light_direction, glm::vec3(0, -1, 0));
  EXPECT_EQ(scene.shading.light_color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(scene.shading.ambient, 0.2f);
  EXPECT_EQ(scene.sampler.wrap[0], WrapMode::ClampToEdge);
  EXPECT_EQ(scene.sampler.wrap[1], WrapMode::MirroredRepeat);
  EXPECT_EQ(scene.sampler.wrap[2], WrapMode::MirroredRepeat);  // axes not listed repeat the last
  EXPECT_FLOAT_EQ(scene.sampler.max_anisotropy, 8.0f);
  EXPECT_FLOAT_EQ(scene.sampler.lod_bias, -0.5f);
  EXPECT_FLOAT_EQ(scene.sampler.min_lod, 1.0f);
  EXPECT_FLOAT_EQ(scene.sampler.max_lod, 6.0f);
  EXPECT_EQ(scene.sampler.border_color, BorderColor::OpaqueWhite);

  ASSERT_EQ(scene.textures.size(), 6u);
  const TextureDesc& checker = scene.textures.at("checker");
  EXPECT_EQ(checker.name, "checker");
  EXPECT_EQ(checker.source, TextureSource::Procedural);
  EXPECT_EQ(checker.dimension, 2);
  EXPECT_EQ(checker.size, (std::array<uint32_t, 3>{256, 128, 1}));
  EXPECT_EQ(checker.color_space, ColorSpace::Linear);
  EXPECT_EQ(checker.format, TexelFormat::Rgba16F);
  EXPECT_TRUE(checker.format_given);
  EXPECT_EQ(checker.procedural.pattern, ProceduralPattern::Checkerboard);
  EXPECT_EQ(checker.procedural.cells, 16);
  EXPECT_EQ(checker.procedural.color_a, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(checker.procedural.color_b, glm::vec4(0, 0, 1, 0.5f));

  const TextureDesc& grid = scene.textures.at("grid");
  EXPECT_EQ(grid.procedural.pattern, ProceduralPattern::GridLines);
  EXPECT_EQ(grid.size, (std::array<uint32_t, 3>{64, 64, 1}));  // one size for every axis
  EXPECT_FLOAT_EQ(grid.procedural.line_width, 0.1f);
  EXPECT_FALSE(grid.format_given);
  EXPECT_EQ(grid.color_space, ColorSpace::Srgb);

  EXPECT_EQ(scene.textures.at("zone").procedural.pattern, ProceduralPattern::ZonePlate);
  EXPECT_FLOAT_EQ(scene.textures.at("zone").procedural.frequency, 0.5f);

  const TextureDesc& noise = scene.textures.at("noise");
  EXPECT_EQ(noise.dimension, 3);
  EXPECT_EQ(noise.size, (std::array<uint32_t, 3>{32, 32, 32}));
  EXPECT_EQ(noise.procedural.octaves, 6);
  EXPECT_EQ(noise.procedural.seed, 4000000000u);

  const TextureDesc& ramp = scene.textures.at("ramp");
  EXPECT_EQ(ramp.dimension, 1);
  EXPECT_EQ(ramp.size, (std::array<uint32_t, 3>{256, 1, 1}));
  ASSERT_EQ(ramp.procedural.stops.size(), 4u);
  EXPECT_FLOAT_EQ(ramp.procedural.stops[1].position, 0.5f);
  EXPECT_EQ(ramp.procedural.stops[1].color, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(ramp.procedural.stops[3].color, glm::vec4(1, 1, 1, 1));

  const TextureDesc& photo = scene.textures.at("photo");
  EXPECT_EQ(photo.source, TextureSource::File);
  EXPECT_EQ(photo.dimension, 2);
  EXPECT_EQ(photo.path, (paths.dir() / "textures/brick.png").lexically_normal());
  EXPECT_TRUE(fs::exists(photo.path));

  ASSERT_EQ(scene.objects.size(), 5u);
  const ObjectDesc& plane = scene.objects[0];
  EXPECT_EQ(plane.shape, ShapeType::Plane);
  EXPECT_EQ(plane.texture, "checker");
  EXPECT_EQ(plane.transform.translate, glm::vec3(0, -1, 0));
  EXPECT_EQ(plane.transform.rotate_degrees, glm::vec3(0, 90, 0));
  EXPECT_EQ(plane.transform.scale, glm::vec3(10, 1, 10));
  EXPECT_EQ(plane.uv_scale, glm::vec3(8, 4, 1));
  EXPECT_EQ(plane.uv_offset, glm::vec3(0.5f, 0.25f, 0));
  const ObjectDesc& sphere = scene.objects[1];
  EXPECT_EQ(sphere.shape, ShapeType::Sphere);
  EXPECT_EQ(sphere.transform.scale, glm::vec3(2));
  EXPECT_EQ(sphere.uv_scale, glm::vec3(2, 3, 4));
  EXPECT_EQ(sphere.uv_offset, glm::vec3(1, 2, 3));
  EXPECT_EQ(sphere.segments, 64);
  EXPECT_EQ(sphere.rings, 24);
  EXPECT_EQ(scene.objects[2].uv_scale, glm::vec3(3));
  EXPECT_EQ(scene.objects[2].segments, 12);
  EXPECT_EQ(scene.objects[3].shape, ShapeType::Cube);
  EXPECT_EQ(scene.objects[4].shape, ShapeType::Quad);

  std::vector<std::string> names;
  for (const auto& mode : scene.filters) names.push_back(mode.name);
  EXPECT_EQ(names, (std::vector<std::string>{"hw-nearest", "hw-aniso", "hw-aniso-4"}));
}

TEST(SceneParser, MinimalSceneGetsDefaults) {
  ScenePaths paths;
  SceneDesc scene = loadSceneFile(paths.write("minimal.json", minimalScene().dump()));
  SceneDesc defaults;
  EXPECT_EQ(scene.name, "minimal");
  EXPECT_EQ(scene.description, "");
  EXPECT_EQ(scene.width, defaults.width);
  EXPECT_EQ(scene.height, defaults.height);
  EXPECT_EQ(scene.camera.position, defaults.camera.position);
  EXPECT_EQ(scene.camera.target, defaults.camera.target);
  EXPECT_EQ(scene.camera.up, defaults.camera.up);
  EXPECT_EQ(scene.camera.fov_y_degrees, defaults.camera.fov_y_degrees);
  EXPECT_EQ(scene.camera.near_plane, defaults.camera.near_plane);
  EXPECT_EQ(scene.camera.far_plane, defaults.camera.far_plane);
  EXPECT_EQ(scene.background, defaults.background);
  EXPECT_EQ(scene.interpolation, Interpolation::Perspective);
  EXPECT_EQ(scene.shading.model, ShadingModel::Unlit);
  EXPECT_EQ(scene.shading.light_direction, defaults.shading.light_direction);
  EXPECT_EQ(scene.shading.ambient, defaults.shading.ambient);
  EXPECT_EQ(scene.sampler.wrap, defaults.sampler.wrap);
  EXPECT_EQ(scene.sampler.max_anisotropy, defaults.sampler.max_anisotropy);
  EXPECT_EQ(scene.sampler.min_lod, defaults.sampler.min_lod);
  EXPECT_EQ(scene.sampler.max_lod, defaults.sampler.max_lod);
  EXPECT_EQ(scene.sampler.border_color, defaults.sampler.border_color);
  const TextureDesc& tex = scene.textures.at("checker");
  ProceduralDesc procedural;
  EXPECT_EQ(tex.format, TexelFormat::Rgba8);
  EXPECT_FALSE(tex.format_given);
  EXPECT_EQ(tex.color_space, ColorSpace::Srgb);
  EXPECT_EQ(tex.procedural.cells, procedural.cells);
  EXPECT_EQ(tex.procedural.color_a, procedural.color_a);
  EXPECT_EQ(tex.procedural.color_b, procedural.color_b);
  const ObjectDesc& object = scene.objects.at(0);
  ObjectDesc objectDefaults;
  EXPECT_EQ(object.transform.translate, objectDefaults.transform.translate);
  EXPECT_EQ(object.transform.scale, objectDefaults.transform.scale);
  EXPECT_EQ(object.uv_scale, objectDefaults.uv_scale);
  EXPECT_EQ(object.uv_offset, objectDefaults.uv_offset);
  EXPECT_EQ(object.segments, objectDefaults.segments);
}

TEST(SceneParser, IntegralFloatsCountAsIntegers) {
  ScenePaths paths;
  json scene = minimalScene();
  scene["image"] = json::parse(R"({"width": 256.0, "height": 1e2})");
  SceneDesc desc = loadSceneFile(paths.write("floats.json", scene.dump()));
  EXPECT_EQ(desc.width, 256u);
  EXPECT_EQ(desc.height, 100u);
}

TEST(SceneParser, WrapAcceptsOneNameOrOneToThreeNames) {
  ScenePaths paths;
  json scene = minimalScene();
  scene["sampler"]["wrap"] = "clamp_to_border";
  SceneDesc one = loadSceneFile(paths.write("wrap1.json", scene.dump()));
  EXPECT_EQ(one.sampler.wrap,
            (std::array<WrapMode, 3>{WrapMode::ClampToBorder, WrapMode::ClampToBorder, WrapMode::ClampToBorder}));
  scene["sampler"]["wrap"] = {"repeat", "clamp_to_edge", "mirrored_repeat"};
  SceneDesc three = loadSceneFile(paths.write("wrap3.json", scene.dump()));
  EXPECT_EQ(three.sampler.wrap,
            (std::array<WrapMode, 3>{WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat}));
  expectContains(errorWith("/sampler/wrap", json::array(), "sampler.wrap"), "1 to 3");
  expectContains(errorWith("/sampler/wrap", {"repeat", "repeat", "repeat", "repeat"}, "sampler.wrap"), "1 to 3");
  expectContains(errorWith("/sampler/wrap", {"repeat", "clamp"}, "sampler.wrap[1]"), "clamp_to_edge");
}

// --------------------------------------------------------------------------------------------
// The scene file itself

TEST(SceneParser, MissingFile) {
  ScenePaths paths;
  fs::path file = paths.dir() / "does_not_exist.json";
  try {
    loadSceneFile(file);
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    expectContains(e.what(), "does_not_exist.json");
    expectContains(e.what(), "no such");
  }
}

TEST(SceneParser, DirectoryInsteadOfFile) {
  ScenePaths paths;
  fs::create_directories(paths.dir() / "folder.json");
  try {
    loadSceneFile(paths.dir() / "folder.json");
    FAIL() << "loaded a directory";
  } catch (const InputError& e) {
    expectContains(e.what(), "folder.json");
    expectContains(e.what(), "directory");
  }
}

TEST(SceneParser, EmptyFile) {
  ScenePaths paths;
  fs::path file = paths.write("empty.json", "");
  try {
    loadSceneFile(file);
    FAIL() << "loaded an empty file";
  } catch (const InputError& e) {
    expectContains(e.what(), "empty.json");
    expectContains(e.what(), "empty");
  }
}

// As root the loading runs as nobody (root reads a file without read permission).
TEST(SceneParser, UnreadableFile) {
  ScenePaths paths;
  fs::path file = paths.write("locked.json", minimalScene().dump());
  fs::permissions(file, fs::perms::none);
  std::string problem = test::runUnprivileged([&]() -> std::string {
    try {
      loadSceneFile(file);
      return "loaded an unreadable file";
    } catch (const InputError& e) {
      std::string m = e.what();
      if (m.find("locked.json") == std::string::npos || m.find("cannot open") == std::string::npos)
        return "unexpected message: " + m;
    }
    return "";
  });
  EXPECT_EQ(problem, "");
}

// --------------------------------------------------------------------------------------------
// JSON syntax and structure

TEST(SceneParser, MalformedJson) {
  std::string message = expectError("{\"textures\": {}, \"objects\": [1, 2,]}", "objects[2]");
  expectContains(message, "malformed JSON");
  expectContains(message, "byte");
  message = expectError("{\"camera\": {\"fov_y\": }", "camera.fov_y");
  expectContains(message, "malformed JSON");
  message = expectError("not json at all", "<root>");
  expectContains(message, "line 1");
  expectError("{\"textures\": {", "textures");
}

TEST(SceneParser, RootNotAnObject) {
  expectContains(expectError("[1, 2, 3]", "<root>"), "expected an object");
  expectContains(expectError("42", "<root>"), "expected an object");
}

TEST(SceneParser, DuplicateKey) {
  std::string message = expectError(
      R"({"objects": [{"shape": "quad", "shape": "cube"}], "textures": {}, "filters": []})", "objects[0].shape");
  expectContains(message, "duplicate key");
}

TEST(SceneParser, DeepNesting) {
  std::string deep = "{\"description\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  std::string path = "description";
  for (int i = 0; i < 63; ++i) path += "[0]";  // the root object and 63 arrays are open
  expectContains(expectError(deep, path), "nested more than 64 levels");
}

TEST(SceneParser, MistypedModeNamesGetTheNearestName) {
  expectContains(errorWith("/filters/0", "trilinaer", "filters[0]"), "\"trilinaer\" (did you mean \"trilinear\"?)");
  expectContains(errorWith("/filters/0", "hw-anis-8", "filters[0]"), "(did you mean \"hw-aniso-8\"?)");
  EXPECT_EQ(errorWith("/filters/0", "qqqqqq", "filters[0]").find("did you mean"), std::string::npos);
  // A scene's own mode is a candidate too, in filters and in bench.max_rmse.
  ScenePaths paths;
  paths.write("lanczos2.frag", "#version 460\n");
  auto error = [&](const json& scene) {
    try {
      loadSceneFile(paths.write("own_mode.json", scene.dump()));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  json scene = minimalScene();
  scene["filter_modes"] = {{"lanczos2", {{"shader", "lanczos2.frag"}}}};
  scene["filters"] = {"lanczos"};
  expectContains(error(scene), "filters[0]: unknown filter mode \"lanczos\" (did you mean \"lanczos2\"?)");
  scene["filters"] = {"lanczos2"};
  scene["bench"] = {{"max_rmse", {{"lancsoz2", 0.1}}}};
  expectContains(error(scene),
                 "bench.max_rmse.lancsoz2: unknown filter mode \"lancsoz2\" (did you mean \"lanczos2\"?)");
}

TEST(SceneParser, UnknownKeys) {
  json scene = minimalScene();
  scene["colour"] = 1;
  expectContains(expectSceneError(scene, "colour"), "unknown key");
  expectContains(errorWith("/image/widht", 100, "image.widht"), "width, height");
  expectContains(errorWith("/image/widht", 100, "image.widht"), "unknown key (did you mean \"width\"?)");
  EXPECT_EQ(errorWith("/image/xyzzy", 100, "image.xyzzy").find("did you mean"), std::string::npos);
  expectSceneError(
      [] {
        json s = minimalScene();
        s["objects"][0]["transform"] = {{"translate", {0, 0, 0}}, {"rotation", {0, 0, 0}}};
        return s;
      }(),
      "objects[0].transform.rotation");
  expectContains(errorWith("/textures/checker/path", "x.png", "textures.checker.path"), "\"file\"");
  expectSceneError(
      [] {
        json s = minimalScene();
        s["textures"]["ramp"] = json::parse(R"({"pattern": "ramp", "size": [8],
        "stops": [{"position": 0, "color": [0,0,0]}, {"pos": 1, "color": [1,1,1]}]})");
        return s;
      }(),
      "textures.ramp.stops[1].pos");
}

TEST(SceneParser, WrongTypes) {
  expectContains(errorWith("/image/width", "512", "image.width"), "got string \"512\"");
  expectContains(errorWith("/camera/position", "origin", "camera.position"), "array of 3");
  expectContains(errorWith("/textures", json::array({1}), "textures"), "object");
  expectContains(errorWith("/objects", json::object(), "objects"), "array");
  expectContains(errorWith("/description", 5, "description"), "string");
  expectContains(errorWith("/camera", true, "camera"), "expected an object, got true");
  expectContains(errorWith("/objects/0/texture", 3, "objects[0].texture"), "string");
  expectContains(errorWith("/filters/0", nullptr, "filters[0]"), "got null");
  expectContains(errorWith("/objects/0/transform/scale", "big", "objects[0].transform.scale"), "positive");
}

TEST(SceneParser, WrongArrayLengths) {
  expectContains(errorWith("/camera/position", {1, 2}, "camera.position"), "array of 3 numbers");
  expectContains(errorWith("/background", {1, 2}, "background"), "3 or 4");
  expectContains(errorWith("/background", {0, 0, 0, 1, 1}, "background"), "3 or 4");
  expectContains(errorWith("/shading/light_color", {1, 1, 1, 1}, "shading.light_color"), "array of 3");
  expectContains(errorWith("/objects/0/uv_scale", {2}, "objects[0].uv_scale"), "2 or 3");
  expectContains(errorWith("/objects/0/uv_offset", {1, 2, 3, 4}, "objects[0].uv_offset"), "2 or 3");
  expectContains(errorWith("/textures/checker/size", {1, 2, 3, 4}, "textures.checker.size"), "1 to 3");
}

TEST(SceneParser, MissingRequiredFields) {
  for (const char* key : {"textures", "objects", "filters"}) {
    json scene = minimalScene();
    scene.erase(key);
    expectContains(expectSceneError(scene, key), "required");
  }
  json scene = minimalScene();
  scene["objects"][0].erase("shape");
  expectContains(expectSceneError(scene, "objects[0].shape"), "required");
  scene = minimalScene();
  scene["objects"][0].erase("texture");
  expectContains(expectSceneError(scene, "objects[0].texture"), "required");
  scene = minimalScene();
  scene["textures"]["checker"].erase("size");
  expectContains(expectSceneError(scene, "textures.checker.size"), "required");
  scene = minimalScene();
  scene["textures"]["photo"] = {{"type", "file"}};
  expectContains(expectSceneError(scene, "textures.photo.path"), "required");
  scene = minimalScene();
  scene["textures"]["ramp"] = {{"pattern", "ramp"}, {"size", {16}}};
  expectContains(expectSceneError(scene, "textures.ramp.stops"), "required");
  scene = minimalScene();
  scene["textures"]["ramp"] = json::parse(R"({"pattern": "ramp", "size": [8],
      "stops": [{"position": 0, "color": [0,0,0]}, {"position": 1}]})");
  expectContains(expectSceneError(scene, "textures.ramp.stops[1].color"), "required");
}

TEST(SceneParser, EmptyRequiredCollections) {
  expectContains(errorWith("/textures", json::object(), "textures"), "at least one texture");
  expectContains(errorWith("/objects", json::array(), "objects"), "at least one object");
  expectContains(errorWith("/filters", json::array(), "filters"), "non-empty");
}

TEST(SceneParser, EnumsListAllowedValues) {
  expectContains(errorWith("/objects/0/shape", "torus", "objects[0].shape"),
                 "one of plane, quad, cube, sphere, cylinder, got string \"torus\"");
  expectContains(errorWith("/interpolation", "linear", "interpolation"), "perspective, affine");
  expectContains(errorWith("/shading/model", "phong", "shading.model"), "unlit, lambert");
  expectContains(errorWith("/sampler/wrap", "clamp", "sampler.wrap"),
                 "repeat, mirrored_repeat, clamp_to_edge, clamp_to_border");
  expectContains(errorWith("/sampler/border_color", "red", "sampler.border_color"),
                 "transparent_black, opaque_black, opaque_white");
  expectContains(errorWith("/textures/checker/pattern", "stripes", "textures.checker.pattern"),
                 "checkerboard, grid, zone_plate, noise, ramp");
  expectContains(errorWith("/textures/checker/format", "rgb8", "textures.checker.format"),
                 "rgba8, rgba16, rgba16f, rgba32f");
  expectContains(errorWith("/textures/checker/color_space", "SRGB", "textures.checker.color_space"), "srgb, linear");
  expectContains(errorWith("/textures/checker/type", "image", "textures.checker.type"), "procedural, file");
}

TEST(SceneParser, InfiniteAndNanNumbers) {
  // nlohmann rejects an overflowing literal while parsing; the path still points at it.
  std::string message = expectError(R"({"camera": {"fov_y": 1e999}})", "camera.fov_y");
  expectContains(message, "1e999");
  expectError(R"({"camera": {"position": [0, -1e999, 0]}})", "camera.position[1]");
  // A JSON value built in code can hold infinity or NaN: parseScene rejects both.
  for (double bad : {std::numeric_limits<double>::infinity(), std::nan("")}) {
    json scene = minimalScene();
    scene["objects"][0]["transform"]["translate"] = {0, bad, 0};
    try {
      parseScene(scene, "code.json");
      FAIL() << "accepted " << bad;
    } catch (const InputError& e) {
      expectContains(e.what(), "code.json: objects[0].transform.translate[1]: expected a finite number");
    }
  }
  // Finite as a double but not as a float.
  expectContains(errorWith("/camera/far", 1e300, "camera.far"), "out of range");
}

TEST(SceneParser, NonIntegers) {
  expectContains(errorWith("/image/width", 512.5, "image.width"), "integer");
  expectContains(errorWith("/textures/checker/size/1", 63.9, "textures.checker.size[1]"), "integer");
  expectContains(errorWith("/textures/checker/cells", 2.5, "textures.checker.cells"), "integer");
  expectContains(errorWith("/textures/checker/seed", -1, "textures.checker.seed"), "integer from 0");
  expectContains(errorWith("/textures/checker/seed", 4294967296ull, "textures.checker.seed"), "4294967295");
  expectContains(errorWith("/textures/checker/dimension", true, "textures.checker.dimension"), "integer");
}

TEST(SceneParser, ZeroOrNegativeSizes) {
  expectContains(errorWith("/image/width", 0, "image.width"), "from 1 to 16384, got 0");
  expectContains(errorWith("/image/height", -5, "image.height"), "got -5");
  expectContains(errorWith("/textures/checker/size/0", 0, "textures.checker.size[0]"), "got 0");
  expectContains(errorWith("/objects/0/transform/scale", {1, -1, 1}, "objects[0].transform.scale[1]"),
                 "expected a positive finite number, got -1");
  expectContains(errorWith("/objects/0/transform/scale", 0, "objects[0].transform.scale"), "positive");
  expectContains(errorWith("/textures/checker/cells", 0, "textures.checker.cells"), "got 0");
  expectContains(errorWith("/textures/checker/octaves", 0, "textures.checker.octaves"), "1 to 16");
  expectContains(errorWith("/textures/checker/octaves", 17, "textures.checker.octaves"), "1 to 16");
  expectContains(errorWith("/textures/checker/line_width", 0, "textures.checker.line_width"), "above 0");
  expectContains(errorWith("/textures/checker/frequency", -1, "textures.checker.frequency"), "positive");
  expectContains(errorWith("/objects/0/uv_scale", {1, 0}, "objects[0].uv_scale[1]"), "non-zero");
}

TEST(SceneParser, SegmentsAndRings) {
  json scene = minimalScene();
  scene["objects"][0] = {{"shape", "sphere"}, {"texture", "checker"}, {"segments", 2}};
  expectContains(expectSceneError(scene, "objects[0].segments"), "from 3 to 1024");
  scene["objects"][0]["segments"] = kMaxSegments + 1;
  expectContains(expectSceneError(scene, "objects[0].segments"), "from 3 to 1024, got 1025");
  scene["objects"][0]["segments"] = 3;
  scene["objects"][0]["rings"] = 1;
  expectContains(expectSceneError(scene, "objects[0].rings"), "from 2 to 1024");
  scene["objects"][0] = {{"shape", "cube"}, {"texture", "checker"}, {"segments", 8}};
  expectContains(expectSceneError(scene, "objects[0].segments"), "only sphere and cylinder");
  scene["objects"][0] = {{"shape", "cylinder"}, {"texture", "checker"}, {"rings", 8}};
  expectContains(expectSceneError(scene, "objects[0].rings"), "only sphere");
}

TEST(SceneParser, SizesAboveTheLimits) {
  expectContains(errorWith("/image/width", kMaxImageSize + 1, "image.width"), "16384, got 16385");
  expectContains(errorWith("/image/height", 1ull << 40, "image.height"), "16384");
  expectContains(errorWith("/textures/checker/size/0", 16385, "textures.checker.size[0]"), "16384");
  json scene = minimalScene();
  scene["textures"]["checker"]["size"] = {4096, 4096, 4096};
  expectContains(expectSceneError(scene, "textures.checker.size"), "texels; the limit");
}

TEST(SceneParser, CameraChecks) {
  expectContains(errorWith("/camera/near", 0, "camera.near"), "positive");
  expectContains(errorWith("/camera/near", -1, "camera.near"), "positive");
  expectContains(errorWith("/camera/far", 0.05, "camera.far"), "greater than near");
  expectContains(errorWith("/camera/near", 200, "camera.near"), "greater than near");  // default far 100
  expectContains(errorWith("/camera/fov_y", 0, "camera.fov_y"), "below 180");
  expectContains(errorWith("/camera/fov_y", 180, "camera.fov_y"), "below 180");
  expectContains(errorWith("/camera/fov_y", -10, "camera.fov_y"), "got -10");
  json scene = minimalScene();
  scene["camera"] = {{"position", {1, 2, 3}}, {"target", {1, 2, 3}}};
  expectContains(expectSceneError(scene, "camera.target"), "same point");
  scene["camera"] = {{"up", {0, 0, 0}}};
  expectContains(expectSceneError(scene, "camera.up"), "zero length");
  scene["camera"] = {{"position", {0, 5, 0}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}};
  expectContains(expectSceneError(scene, "camera.up"), "camera looks along its up vector");
  scene["camera"] = {{"position", {0, 5, 0}}, {"target", {0, 0, 0}}, {"up", {0, 0, -1}}};
  ScenePaths paths;
  EXPECT_NO_THROW(loadSceneFile(paths.write("down.json", scene.dump())));  // looking down, z up: fine
}

TEST(SceneParser, ShadingChecks) {
  expectContains(errorWith("/shading/light_direction", {0, 0, 0}, "shading.light_direction"), "zero length");
  expectContains(errorWith("/shading/ambient", 1.5, "shading.ambient"), "from 0 to 1");
  expectContains(errorWith("/shading/ambient", -0.1, "shading.ambient"), "from 0 to 1");
  expectContains(errorWith("/shading/light_color", {1, -1, 1}, "shading.light_color[1]"), "non-negative");
}

TEST(SceneParser, SamplerChecks) {
  json scene = minimalScene();
  scene["sampler"] = {{"min_lod", 5}, {"max_lod", 2}};
  expectContains(expectSceneError(scene, "sampler.min_lod"), "must not exceed max_lod");
  expectContains(errorWith("/sampler/max_anisotropy", 0.5, "sampler.max_anisotropy"), "from 1 to 16");
  expectContains(errorWith("/sampler/max_anisotropy", 17, "sampler.max_anisotropy"), "from 1 to 16");
  expectContains(errorWith("/sampler/min_lod", -1, "sampler.min_lod"), "non-negative");
}

TEST(SceneParser, ColorChecks) {
  expectContains(errorWith("/background", {0, 0, 0, 2}, "background[3]"), "alpha from 0 to 1");
  expectContains(errorWith("/textures/checker/color_a", {0, -0.5, 0}, "textures.checker.color_a[1]"), "non-negative");
}

TEST(SceneParser, FileTextureMissing) {
  std::string message =
      errorWith("/textures/photo", {{"type", "file"}, {"path", "nope/missing.png"}}, "textures.photo.path");
  expectContains(message, "not found");
  expectContains(message, "missing.png");
}

TEST(SceneParser, FileTextureIsADirectory) {
  ScenePaths paths;
  fs::create_directories(paths.dir() / "images");
  json scene = minimalScene();
  scene["textures"]["photo"] = {{"type", "file"}, {"path", "images"}};
  fs::path file = paths.write("dir_texture.json", scene.dump());
  try {
    loadSceneFile(file);
    FAIL() << "accepted a directory as a texture file";
  } catch (const InputError& e) {
    expectContains(e.what(), "dir_texture.json: textures.photo.path:");
    expectContains(e.what(), "is a directory");
  }
}

TEST(SceneParser, FileTextureUnreadable) {
  ScenePaths paths;
  fs::path image = paths.write("locked.png", "x");
  fs::permissions(image, fs::perms::none);
  json scene = minimalScene();
  scene["textures"]["photo"] = {{"type", "file"}, {"path", "locked.png"}};
  fs::path scene_file = paths.write("locked_texture.json", scene.dump());
  std::string problem = test::runUnprivileged([&]() -> std::string {
    try {
      loadSceneFile(scene_file);
      return "accepted an unreadable texture file";
    } catch (const InputError& e) {
      std::string m = e.what();
      for (const char* part : {"textures.photo.path:", "cannot open", "locked.png"})
        if (m.find(part) == std::string::npos) return "unexpected message: " + m;
    }
    return "";
  });
  EXPECT_EQ(problem, "");
}

TEST(SceneParser, FileTextureOtherChecks) {
  expectContains(errorWith("/textures/photo", {{"type", "file"}, {"path", ""}}, "textures.photo.path"), "non-empty");
  expectContains(
      errorWith("/textures/photo", {{"type", "file"}, {"path", "a.png"}, {"size", {4}}}, "textures.photo.size"),
      "unknown key for a file texture");
  ScenePaths paths;
  paths.write("ok.png", "x");
  json scene = minimalScene();
  scene["textures"]["photo"] = {{"type", "file"}, {"path", (paths.dir() / "ok.png").string()}, {"dimension", 3}};
  expectContains(expectSceneError(scene, "textures.photo.dimension"), "from 1 to 2");
}

TEST(SceneParser, PatternMustFitDimension) {
  expectContains(errorWith("/textures/checker", {{"pattern", "grid"}, {"size", {8, 8, 8}}}, "textures.checker.pattern"),
                 "grid pattern needs a 2D texture, but this texture is 3D");
  expectContains(errorWith("/textures/checker", {{"pattern", "zone_plate"}, {"size", {8}}}, "textures.checker.pattern"),
                 "needs a 2D texture");
  json ramp = json::parse(R"({"pattern": "ramp", "size": [8, 8],
      "stops": [{"position": 0, "color": [0,0,0]}, {"position": 1, "color": [1,1,1]}]})");
  expectContains(errorWith("/textures/checker", ramp, "textures.checker.pattern"), "needs a 1D texture");
  // checkerboard and noise take any dimension
  ScenePaths paths;
  json scene = minimalScene();
  scene["textures"]["c1"] = {{"pattern", "checkerboard"}, {"size", {8}}};
  scene["textures"]["c3"] = {{"pattern", "checkerboard"}, {"size", {8}}, {"dimension", 3}};
  scene["textures"]["n1"] = {{"pattern", "noise"}, {"size", {8}}};
  SceneDesc desc = loadSceneFile(paths.write("dims.json", scene.dump()));
  EXPECT_EQ(desc.textures.at("c1").dimension, 1);
  EXPECT_EQ(desc.textures.at("c3").dimension, 3);
  EXPECT_EQ(desc.textures.at("c3").size, (std::array<uint32_t, 3>{8, 8, 8}));
  expectContains(errorWith("/textures/checker/dimension", 3, "textures.checker.size"),
                 "has 2 sizes but dimension is 3");
}

TEST(SceneParser, RampStops) {
  auto rampWith = [](const char* stops) {
    json scene = minimalScene();
    scene["textures"]["ramp"] = json::parse(std::string(R"({"pattern": "ramp", "size": [8], "stops": )") + stops + "}");
    return scene;
  };
  expectContains(expectSceneError(rampWith(R"([{"position": 0, "color": [0,0,0]}])"), "textures.ramp.stops"),
                 "2 to 256");
  expectContains(expectSceneError(rampWith(R"([{"position": 0, "color": [0,0,0]},
                                          {"position": 1.5, "color": [1,1,1]}])"),
                                  "textures.ramp.stops[1].position"),
                 "from 0 to 1");
  expectContains(expectSceneError(rampWith(R"([{"position": 0.6, "color": [0,0,0]},
                                          {"position": 0.4, "color": [1,1,1]}])"),
                                  "textures.ramp.stops[1]"),
                 "must not decrease");
  expectContains(errorWith("/textures/checker/stops", json::array(), "textures.checker.stops"),
                 "only the ramp pattern");
}

TEST(SceneParser, TooManyTextures) {
  json scene = minimalScene();
  for (size_t i = 0; i < kMaxTextures; ++i) scene["textures"]["t" + std::to_string(i)] = {{"size", {4}}};
  expectContains(expectSceneError(scene, "textures"), "scene has 65 textures; the limit is 64");
}

TEST(SceneParser, BadTextureName) {
  json scene = minimalScene();
  scene["textures"]["my texture"] = {{"size", {4}}};
  expectContains(expectSceneError(scene, "textures[\"my texture\"]"), "texture name");
}

TEST(SceneParser, TooManyObjects) {
  json scene = minimalScene();
  scene["objects"] = json::array();
  for (size_t i = 0; i <= kMaxObjects; ++i) scene["objects"].push_back({{"shape", "quad"}, {"texture", "checker"}});
  expectContains(expectSceneError(scene, "objects"), "scene has 4097 objects; the limit is 4096");
}

// A million objects are refused by their count before any is parsed: were they parsed first, the
// first `{}` would fail on its missing "shape" instead. (No timing: the sanitizer build on a
// loaded machine took 10.6 s where a plain build takes well under one.)
TEST(SceneParser, MillionObjectsAreRefusedByTheirCountBeforeAnyIsParsed) {
  std::string text = R"({"textures": {"t": {"size": [4]}}, "filters": ["hw-bilinear"], "objects": [)";
  const size_t count = 1000000;
  text.reserve(text.size() + count * 3 + 4);
  for (size_t i = 0; i < count; ++i) text += i == 0 ? "{}" : ",{}";
  text += "]}";
  std::string message = expectError(text, "objects");
  expectContains(message, "scene has 1000000 objects; the limit is 4096");
  EXPECT_EQ(message.find("shape"), std::string::npos) << message;
}

TEST(SceneParser, UndefinedTexture) {
  std::string message = errorWith("/objects/0/texture", "bricks", "objects[0].texture");
  expectContains(message, "no texture named \"bricks\"");
  expectContains(message, "checker");
}

TEST(SceneParser, Filters) {
  expectContains(errorWith("/filters/0", "hw-bicubic", "filters[0]"), "hw-trilinear");
  expectContains(errorWith("/filters/0", "hw-aniso-32", "filters[0]"), "unknown filter mode");
  expectContains(errorWith("/filters", {"hw-nearest", "hw-bilinear", "hw-nearest"}, "filters[2]"), "listed twice");
  expectContains(errorWith("/filters", "hw-nearest", "filters"), "array");
}

TEST(SceneParser, MessagesStayOnOneLine) {
  // A newline in an unknown key, and one in the file name.
  json scene = minimalScene();
  scene["bad\nkey"] = 1;
  expectError(scene.dump(), "[\"bad\\nkey\"]");
  ScenePaths paths;
  fs::path file = paths.write("new\nline.json", scene.dump());
  try {
    loadSceneFile(file);
    FAIL() << "loaded a scene with an unknown key";
  } catch (const InputError& e) {
    std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    expectContains(message, "new?line.json");
  }
}

}  // namespace
}  // namespace tf
