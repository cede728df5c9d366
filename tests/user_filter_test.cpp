// Filter modes a scene declares (`filter_modes`, docs/writing-a-filter.md): the parser's checks,
// the filter-author interface's errors, and the examples of scenes/examples/ through every
// command (render, compare, bench, check, watch, --filter), plus what an untrusted filter cannot
// do (loop for ever, read out of bounds).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "child_process.h"
#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "scene/filter_registry.h"
#include "scene/scene_parser.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path kExamples = fs::path(TEXFILTER_SOURCE_DIR) / "scenes/examples";

// A small scene around a declared mode `decl` (JSON of its declaration).
std::string userFilterScene(const std::string& decl, const std::string& filters = R"(["mine", "hw-trilinear"])") {
  return R"({"image": {"width": 64, "height": 48},
  "camera": {"position": [0, 1, 0], "target": [0, 0, -6], "fov_y": 60, "near": 0.05, "far": 200},
  "textures": {"t": {"pattern": "checkerboard", "size": [64, 64], "cells": 8, "color_space": "srgb"}},
  "objects": [{"shape": "plane", "texture": "t", "transform": {"scale": [50, 1, 50]}, "uv_scale": [25, 25]}],
  "filter_modes": {"mine": )" +
         decl + R"(},
  "filters": )" +
         filters + "}";
}

const char* kTrilinearFilter = R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"
vec4 filterTexture(Footprint f) { return mipLinear(f.coord, clampLod(lodFromLongerEdge(f))); }
)";

std::string parseError(const TempDir& dir, const std::string& scene_text) {
  fs::path scene = dir.write("scene.json", scene_text);
  try {
    loadSceneFile(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UserFilterScene, ADeclaredModeParsesWithItsTraits) {
  TempDir dir;
  dir.write("mine.frag", kTrilinearFilter);
  fs::path scene_file = dir.write(
      "scene.json", userFilterScene(R"({"shader": "mine.frag", "needs": ["mip_chain"], "compare_with": "hw-trilinear",
                                  "max_rmse": 0.1, "description": "trilinear, as a user writes it"})"));
  SceneDesc scene = loadSceneFile(scene_file);
  ASSERT_EQ(scene.filters.size(), 2u);
  const FilterMode& mode = scene.filters[0];
  EXPECT_EQ(mode.name, "mine");
  EXPECT_TRUE(mode.traits().declared_by_scene);
  EXPECT_EQ(mode.kind(), FilterKind::UserShader);
  EXPECT_TRUE(mode.needsMipChain());
  EXPECT_FALSE(mode.needsSat());
  EXPECT_EQ(mode.traits().fragment_shader, fs::canonical(dir / "mine.frag"));
  EXPECT_EQ(mode.traits().judgement, TwinJudgement::Conformance);
  EXPECT_EQ(hardwarePartner(mode, scene.declared_filter_modes)->name, "hw-trilinear");
  EXPECT_NEAR(scene.bench.max_rmse_by_mode.at("mine"), 0.1, 1e-7);
  EXPECT_EQ(mode.traits().summary, "trilinear, as a user writes it");
  // --filter names it too, and the built-in modes still parse.
  SceneOverrides overrides;
  overrides.filters = {"mine", "aniso-8"};
  SceneDesc overridden = applyOverrides(scene, overrides);
  ASSERT_EQ(overridden.filters.size(), 2u);
  EXPECT_EQ(overridden.filters[0].name, "mine");
  overrides.filters = {"yours"};
  EXPECT_THROW(applyOverrides(scene, overrides), InputError);
}

TEST(UserFilterScene, BadDeclarationsNameTheField) {
  TempDir dir;
  dir.write("mine.frag", kTrilinearFilter);
  fs::create_directories(dir / "folder.frag");
  dir.write("mine.vert", kTrilinearFilter);
  dir.write("mine.comp", kTrilinearFilter);
  struct Case {
    std::string decl, filters, field, words;
  };
  const std::string listed = R"(["mine"])";
  const std::vector<Case> cases = {
      {R"({"shader": "missing.frag"})", listed, "filter_modes.mine.shader", "file not found"},
      {R"({"shader": "folder.frag"})", listed, "filter_modes.mine.shader", "directory"},
      {R"({"shader": "mine.vert"})", listed, "filter_modes.mine.shader", "ends in .frag"},
      {R"({"shader": "mine.comp"})", listed, "filter_modes.mine.shader", "ends in .frag"},
      {R"({"shader": "mine.frag", "colour": 1})", listed, "filter_modes.mine.colour", "unknown key"},
      {R"({"needs": ["mip_chain"]})", listed, "filter_modes.mine.shader", "required"},
      {R"({"shader": "mine.frag", "needs": ["mips"]})", listed, "filter_modes.mine.needs[0]", "unknown need"},
      {R"({"shader": "mine.frag", "needs": "sat"})", listed, "filter_modes.mine.needs", "array"},
      {R"({"shader": "mine.frag", "compare_with": "trilinear"})", listed, "filter_modes.mine.compare_with",
       "hardware mode"},
      {R"({"shader": "mine.frag", "compare_with": "hw-aniso-16"})", listed, "filter_modes.mine.compare_with",
       "min_psnr_db"},
      {R"({"shader": "mine.frag", "min_psnr_db": 30})", listed, "filter_modes.mine.min_psnr_db", "compare_with"},
      {R"({"shader": "mine.frag", "max_rmse": -1})", listed, "filter_modes.mine.max_rmse", "positive"},
      {R"({"shader": "mine.frag"})", R"(["yours"])", "filters[0]", "unknown filter mode"},
  };
  for (const auto& c : cases) {
    std::string error = parseError(dir, userFilterScene(c.decl, c.filters));
    EXPECT_NE(error.find(c.field), std::string::npos) << c.decl << ": " << error;
    EXPECT_NE(error.find(c.words), std::string::npos) << c.decl << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
  }
  // Names: not a built-in, not a reserved family prefix, a file-name-safe word.
  for (const char* name :
       {"trilinear", "aniso-4", "hw-mine", "hwtap-mine", "oiio-mine", "Mine", "my_filter", "default", "9x"}) {
    std::string text = userFilterScene(R"({"shader": "mine.frag"})", R"(["hw-trilinear"])");
    text.replace(text.find("\"mine\":"), 6, std::string("\"") + name + "\"");
    std::string error = parseError(dir, text);
    EXPECT_NE(error.find("filter_modes"), std::string::npos) << name << ": " << error;
  }
}

TEST(UserFilterScene, TheSchemaKnowsFilterModes) {
  auto schema = nlohmann::json::parse(runCli("schema").output);
  ASSERT_TRUE(schema["properties"].contains("filter_modes"));
  EXPECT_EQ(schema["definitions"]["filter_mode"]["required"], nlohmann::json::array({"shader"}));
}

// The interface's errors: glslang's file:line for a compile error, a named entry point for a
// missing or misdeclared filterTexture; exit 2, one line each, nothing written.
TEST(UserFilterCli, ShaderErrorsAreExitTwoWithFileAndLine) {
  TempDir dir;
  fs::path scene = dir.write("scene.json", userFilterScene(R"({"shader": "mine.frag", "needs": ["mip_chain"]})"));
  dir.write("mine.frag", std::string(kTrilinearFilter) + "float broken = ;\n");
  CommandResult r = runCli("render " + scene.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("mine.frag:5:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/scene-mine.png"));

  dir.write("mine.frag", R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"
vec4 filterTexture(vec3 coord) { return vec4(coord, 1.0); }
)");
  r = runCli("render " + scene.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("mine.frag"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vec4 filterTexture(Footprint f)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/scene-mine.png"));
}

// The examples through render: both filters draw something of their own, unlike the hardware's.
TEST(UserFilterCli, TheExamplesRenderAndDifferFromTheHardware) {
  TempDir dir;
  CommandResult r = runCli("render " + (kExamples / "user_filters.json").string() + " -o " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto bicubic = readPixels(dir / "user_filters-bicubic-bspline.png");
  auto gaussian = readPixels(dir / "user_filters-gaussian-probes.png");
  auto trilinear = readPixels(dir / "user_filters-hw-trilinear.png");
  ASSERT_FALSE(bicubic.empty());
  ASSERT_EQ(bicubic.size(), trilinear.size());
  ASSERT_EQ(gaussian.size(), trilinear.size());
  EXPECT_NE(bicubic, trilinear);
  EXPECT_NE(gaussian, trilinear);
  EXPECT_NE(gaussian, bicubic);
}

// compare (against compare_with, by the declared PSNR floor), bench (scored, in report.json
// with its bound) and check (goldens in tests/golden/user_filters) on the examples.
TEST(UserFilterCli, CompareBenchAndCheckTakeTheExamples) {
  TempDir dir;
  const std::string scene = (kExamples / "user_filters.json").string();
  CommandResult r = runCli("compare " + scene + " --json " + (dir / "compare.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  auto compare = nlohmann::json::parse(readFile(dir / "compare.json"));
  std::map<std::string, std::string> partners;
  for (const auto& result : compare["results"]) partners[result["custom"]] = result["hardware"];
  EXPECT_EQ(partners["bicubic-bspline"], "hw-trilinear") << compare.dump();
  EXPECT_EQ(partners["gaussian-probes"], "hw-aniso-16") << compare.dump();

  r = runCli("bench " + scene + " --runs 1 --no-peer --reference-samples 64 -o " + (dir / "bench").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  auto report = nlohmann::json::parse(readFile(dir / "bench/report.json"));
  int found = 0;
  for (const auto& s : report["scenes"])
    for (const auto& m : s["modes"])
      if (m["mode"] == "bicubic-bspline" || m["mode"] == "gaussian-probes") {
        ++found;
        EXPECT_GT(m["rmse"].get<double>(), 0.0) << m.dump();
        EXPECT_LT(m["rmse"].get<double>(), 0.2) << m.dump();
        EXPECT_NEAR(m["max_rmse"].get<double>(), 0.2, 1e-7) << m.dump();
      }
  EXPECT_EQ(found, 2) << report.dump();

  r = runCli("check " + scene + " --golden " + TEXFILTER_SOURCE_DIR "/tests/golden -o " + (dir / "check").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bicubic-bspline"), std::string::npos) << r.output;
}

// A filter that overshoots (as a ringing kernel does) writes values a PNG clamps away, and here
// one NaN besides; the hardware mode beside it has none.
const char* kOvershootingFilter = R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"
vec4 filterTexture(Footprint f) {
  if (gl_FragCoord.x < 1.0 && gl_FragCoord.y > 47.0) return vec4(uintBitsToFloat(0x7fc00000u));
  return vec4(1.5 * mipLinear(f.coord, clampLod(lodFromLongerEdge(f))).rgb - 0.25, 1.0);
}
)";

TEST(UserFilterCli, PixelsOutsideZeroOneAndNanAreCountedByRenderAndCheck) {
  TempDir dir;
  dir.write("mine.frag", kOvershootingFilter);
  const fs::path scene = dir.write("scene.json", userFilterScene(R"({"shader": "mine.frag", "needs": ["mip_chain"]})"));
  CommandResult r = runCli("render " + quoted(scene) + " -o " + quoted(dir / "render"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(scene: mine: (\d+) of 3072 pixels are outside \[0, 1\])")))
      << r.output;
  const long outside = std::stol(m[1]);
  EXPECT_GT(outside, 100);
  EXPECT_NE(r.output.find("scene: mine: 1 of 3072 pixels are NaN or Inf"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("hw-trilinear: "), std::string::npos) << "the hardware mode stays in range: " << r.output;

  ASSERT_EQ(runCli("check " + quoted(scene) + " --golden " + quoted(dir / "golden") + " --update").exit_code, 0);
  r = runCli("check " + quoted(scene) + " --golden " + quoted(dir / "golden") + " -o " + quoted(dir / "check") +
             " --json " + quoted(dir / "check.json"));
  EXPECT_EQ(r.exit_code, 0) << "a NaN warns: " << r.output;
  auto check = nlohmann::json::parse(readFile(dir / "check.json"));
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : check["results"]) rows[row["mode"]] = row;
  EXPECT_EQ(rows["mine"]["out_of_range_pixels"], outside);
  EXPECT_EQ(rows["mine"]["non_finite_pixels"], 1);
  EXPECT_EQ(rows["mine"]["verdict"], "warn");
  EXPECT_EQ(rows["hw-trilinear"]["out_of_range_pixels"], 0);
  EXPECT_EQ(rows["hw-trilinear"]["verdict"], "pass");
}

TEST(UserFilterCli, PixelsOutsideZeroOneAndNanAreCountedByBench) {
  TempDir dir;
  dir.write("mine.frag", kOvershootingFilter);
  const fs::path scene = dir.write("scene.json", userFilterScene(R"({"shader": "mine.frag", "needs": ["mip_chain"]})"));
  CommandResult r =
      runCli("bench " + quoted(scene) + " --runs 1 --no-peer --reference-samples 16 -o " + quoted(dir / "bench"));
  ASSERT_TRUE(fs::exists(dir / "bench/report.json")) << r.output;
  EXPECT_EQ(r.exit_code, 1) << "a mode with a NaN fails: " << r.output;
  auto report = nlohmann::json::parse(readFile(dir / "bench/report.json"));
  for (const auto& mode : report["scenes"][0]["modes"]) {
    SCOPED_TRACE(mode["mode"].get<std::string>());
    if (mode["mode"] == "mine") {
      EXPECT_GT(mode["out_of_range"].get<long>(), 100);  // over the covered pixels the truth scores
      EXPECT_EQ(mode["non_finite"], 1);
    } else {
      EXPECT_EQ(mode["out_of_range"], 0);
    }
  }
  EXPECT_NE(readFile(dir / "bench/report.md").find("| outside [0, 1] |"), std::string::npos);
}

// watch: an edit of the user's shader (outside the shader folder) and of a file it includes is a
// reload; a broken edit keeps the last good image.
TEST(UserFilterCli, WatchReloadsTheUsersShaderAndItsInclude) {
  TempDir dir;
  dir.write("common.glsl", "vec4 tint() { return vec4(1.0); }\n");
  dir.write("mine.frag", R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"
#include "common.glsl"
vec4 filterTexture(Footprint f) { return tint() * mipLinear(f.coord, clampLod(lodFromLongerEdge(f))); }
)");
  fs::path scene = dir.write("scene.json", userFilterScene(R"({"shader": "mine.frag", "needs": ["mip_chain"]})"));
  ChildProcess child({TEXFILTER_CLI, "watch", scene.string(), "-o", (dir / "out").string(), "--timeout", "300"},
                     {"TEXFILTER_VALIDATE=1"});
  ASSERT_TRUE(child.waitForPrefix("watch: wrote", 60s)) << child.output();
  const fs::path image = dir / "out/scene-mine.png";
  const auto original = readPixels(image);
  ASSERT_FALSE(original.empty());

  dir.write("common.glsl", "vec4 tint() { return vec4(0.5, 1.0, 1.0, 1.0); }\n");
  auto line = child.waitForPrefix("reload 1:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(line->find("ok"), std::string::npos) << *line;
  const auto tinted = readPixels(image);
  EXPECT_NE(tinted, original);

  dir.write("mine.frag", std::string(kTrilinearFilter) + "float broken = ;\n");
  line = child.waitForPrefix("reload 2:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(child.output().find("mine.frag:5:"), std::string::npos) << child.output();
  EXPECT_EQ(readPixels(image), tinted);
  EXPECT_TRUE(child.running());
  EXPECT_EQ(child.terminate(), 0) << child.output();
  EXPECT_EQ(child.output().find("validation:"), std::string::npos) << child.output();
}

// Untrusted code: a filter that never ends is stopped (exit 3, one line naming the mode, no
// image), one that reads far out of bounds cannot reach other memory (robust access: zeros) and
// leaves the other modes' images as they are alone.
TEST(UserFilterCli, ALoopThatNeverEndsIsStoppedAndOutOfBoundsReadsStayInside) {
  TempDir dir;
  dir.write("forever.frag", R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"
vec4 filterTexture(Footprint f) {
  // The condition holds for ever, and no compiler can tell. lavapipe ends every loop after 65535
  // iterations (Mesa's gallivm), so the body is heavy: 16 fetches per iteration, 65535
  // iterations per pixel, far longer than the limit.
  vec4 sum = vec4(0.0);
#define F(k) sum += abs(fetchTexel(ivec3(i + k, k, 0), 0)) + 1.0;
  for (int i = 0; sum.x >= 0.0; ++i) { F(0) F(1) F(2) F(3) F(4) F(5) F(6) F(7) F(8) F(9) F(10) F(11) F(12) F(13) F(14) F(15) }
  return sum;
}
)");
  fs::path scene = dir.write("scene.json", userFilterScene(R"({"shader": "forever.frag"})"));
  auto start = std::chrono::steady_clock::now();
  CommandResult r =
      runCli("render " + scene.string() + " --size 256x192 --draw-timeout 2 -o " + (dir / "out").string());
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("filter mode 'mine' did not finish within 2 s"), std::string::npos) << r.output;
  EXPECT_LT(seconds, 120) << "stopped by the limit, not by the loop";
  EXPECT_FALSE(fs::exists(dir / "out/scene-mine.png"));

  dir.write("outside.frag", R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"
vec4 filterTexture(Footprint f) {
  ivec2 far = ivec2(1 << 20, 1 << 20) + ivec2(gl_FragCoord.xy);
  return texelFetch(texture_2d, far, 0) + objects[1 << 20].uv_scale;
}
)");
  scene = dir.write("scene.json", userFilterScene(R"({"shader": "outside.frag"})"));
  r = runCli("render " + scene.string() + " --validate -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  auto outside = readPixels(dir / "out/scene-mine.png");
  ASSERT_FALSE(outside.empty());
  CommandResult alone = runCli("render " + scene.string() + " --filter hw-trilinear -o " + (dir / "alone").string());
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  EXPECT_EQ(readPixels(dir / "out/scene-hw-trilinear.png"), readPixels(dir / "alone/scene-hw-trilinear.png"));
}

}  // namespace
}  // namespace tf::test
