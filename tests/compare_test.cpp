// `texfilter compare`: every custom mode against its hardware twin through the compare
// criterion on scenes covering magnification, minification, the horizon, the repeat seam,
// mirrored and clamped wrap, odd-sized and 1x1 textures, 1D and 3D textures and affine
// interpolation; the bound itself; and the command's exit codes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "eval/compare.h"
#include "eval/sampler_tolerance.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

std::string scene(const std::string& texture, const std::string& objects, const std::string& camera,
                  const std::string& extra = "") {
  return R"({"image": {"width": 96, "height": 72}, "camera": )" + camera + R"(, "textures": {"t": )" + texture +
         R"(}, "objects": )" + objects + R"(, )" + extra + R"("filters": ["nearest", "bilinear", "nearest-mip-nearest",
         "linear-mip-nearest", "trilinear", "aniso-8", "hwtap-trilinear", "hwtap-aniso-8"]})";
}

const std::string kNoise = R"({"pattern": "noise", "size": [61, 37], "cells": 4})";
const std::string kPlane = R"([{"shape": "plane", "texture": "t", "transform": {"scale": [10, 1, 10]}, "uv_scale": [8, 8]}])";
const std::string kHorizon = R"({"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05})";
const std::string kFront = R"({"position": [0, 0, 2.2], "target": [0, 0, 0], "fov_y": 60})";

struct CompareCase {
  const char* name;
  std::string json;
};

class CompareTest : public VulkanTest, public ::testing::WithParamInterface<CompareCase> {};

TEST_P(CompareTest, EveryPairPasses) {
  TempDir dir;
  SceneDesc s = loadSceneFile(dir.write("s.json", GetParam().json));
  auto modes = comparedModes(s);
  if (s.textures.begin()->second.dimension != 2)
    modes.erase(std::remove_if(modes.begin(), modes.end(), [](const FilterMode& m) { return needsTwoDimensionalTexture(m); }),
                modes.end());
  auto results = compareScene(device(), shaders(), s, modes, nullptr);
  ASSERT_EQ(results.size(), modes.size());
  for (const auto& r : results) {
    SCOPED_TRACE(r.custom);
    EXPECT_TRUE(r.pass) << r.criterion << ": " << r.outside << " pixels outside, psnr " << r.metrics.psnr;
    EXPECT_EQ(r.metrics.non_finite, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, CompareTest,
    ::testing::Values(
        CompareCase{"Horizon", scene(R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8})", kPlane, kHorizon)},
        CompareCase{"Magnification", scene(R"({"pattern": "noise", "size": [8, 8], "cells": 2})",
                                           R"([{"shape": "quad", "texture": "t"}])", kFront)},
        CompareCase{"Minification", scene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [6, 3],
                                                      "transform": {"rotate": [-50, 20, 0]}}])", kFront)},
        CompareCase{"RepeatSeam", scene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [1.5, 1.5],
                                                    "uv_offset": [-0.75, -0.75]}])", kFront)},
        CompareCase{"MirroredRepeat", scene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [3, 3],
                                                        "uv_offset": [-1, -1], "transform": {"rotate": [-40, 0, 0]}}])",
                                            kFront, R"("sampler": {"wrap": "mirrored_repeat"},)")},
        CompareCase{"ClampToEdgeAndBorder",
                    scene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [2, 2], "uv_offset": [-0.5, -0.5],
                                      "transform": {"rotate": [-40, 0, 0]}}])",
                          kFront, R"("sampler": {"wrap": ["clamp_to_edge", "clamp_to_border"], "border_color": "opaque_white"},)")},
        CompareCase{"OddSizedTexture", scene(R"({"pattern": "noise", "size": [37, 23], "cells": 3})", kPlane, kHorizon)},
        CompareCase{"OneTexel", scene(R"({"pattern": "checkerboard", "size": [1, 1], "color_a": [0.3, 0.5, 0.7]})", kPlane,
                                      kHorizon)},
        CompareCase{"OneDimensional",
                    scene(R"({"pattern": "ramp", "size": [100], "stops": [{"position": 0, "color": [0, 0, 0]},
                             {"position": 1, "color": [1, 0.5, 0.2]}]})", kPlane, kHorizon)},
        CompareCase{"SolidTexture", scene(R"({"pattern": "noise", "size": [16, 16, 16], "cells": 2})",
                                          R"([{"shape": "sphere", "texture": "t", "uv_scale": [0.7, 0.7, 0.7]}])",
                                          R"({"position": [0, 0.5, 2.4], "target": [0, 0, 0], "fov_y": 60})")},
        CompareCase{"Affine", scene(R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8})", kPlane, kHorizon,
                                    R"("interpolation": "affine",)")}),
    [](const testing::TestParamInfo<CompareCase>& info) { return std::string(info.param.name); });

TEST(SamplerToleranceTest, TrilinearBoundRejectsTheWrongLevel) {
  // A 16x16 texture of 4x4 cells and a footprint of 4 texels: level 2, where the cells are
  // single texels. The exact trilinear value is accepted, level 0's bilinear value is not.
  CpuTexture t;
  t.dimension = 2;
  for (int level = 0, size = 16; size >= 1; ++level, size /= 2) {
    t.sizes.push_back({size, size, 1});
    std::vector<glm::dvec4> texels(size * size);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        double v = size >= 4 ? double(((x * 4 / size) + (y * 4 / size)) % 2) : 0.5;
        texels[y * size + x] = {v, v, v, 1};
      }
    t.levels.push_back(texels);
  }
  CpuFootprint f{{0.40, 0.40, 0}, {4, 0, 0}, {0, 4, 0}};
  FilterMode trilinear = *parseFilterMode("hw-trilinear");
  ValueRange range = acceptedSamplerRange(trilinear, t, f, {}, SamplerPrecision{});
  glm::dvec4 exact = mipLinear(t, f.coord, 2.0);
  EXPECT_TRUE(range.contains(glm::vec4(exact), 0));
  glm::dvec4 level0 = t.linear(f.coord, 0);
  EXPECT_FALSE(range.contains(glm::vec4(level0), 2.0 / 255)) << "level 0 value " << level0.r << " range "
                                                               << range.lo.r << ".." << range.hi.r;
}

TEST(CompareCommandTest, ExitsOneWhenAShaderLeavesTheBound) {
  TempDir dir;
  std::filesystem::copy(TEXFILTER_SOURCE_DIR "/shaders", dir / "shaders", std::filesystem::copy_options::recursive);
  // Sabotage: the shorter edge instead of the lecture's longer edge.
  auto path = dir / "shaders/filters/trilinear.frag";
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto at = text.find("lodFromLongerEdge");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 17, "lodFromShorterEdge");
  dir.write("shaders/filters/trilinear.frag", text);
  auto scene_file = dir.write("plane.json", scene(R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8})", kPlane, kHorizon));
  auto good = runCli("compare '" + scene_file.string() + "' --filter trilinear -o '" + (dir / "good").string() + "'");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  auto bad = runCli("--shader-dir '" + (dir / "shaders").string() + "' compare '" + scene_file.string() +
                    "' --filter trilinear -o '" + (dir / "bad").string() + "' --json '" + (dir / "r.json").string() + "'");
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("trilinear vs hw-trilinear"), std::string::npos) << bad.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "bad/plane-trilinear-vs-hw-diff.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r.json"));
}

// A fact about lavapipe the README states: its level of detail is 0.5 * log2~(rho^2), log2~ the
// piecewise-linear approximation (exponent + mantissa - 1), up to 0.043 levels below log2(rho).
// Custom trilinear given that log2 (a modified copy of the shaders) matches hw-trilinear to the
// last bits; with the exact log2 it does not. Only on lavapipe: other drivers compute it their way.
TEST(CompareCommandTest, LavapipeLevelOfDetailIsHalfAPiecewiseLinearLog2OfRhoSquared) {
  if (runCli("devices").output.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not lavapipe";
  TempDir dir;
  std::filesystem::copy(TEXFILTER_SOURCE_DIR "/shaders", dir / "shaders", std::filesystem::copy_options::recursive);
  auto path = dir / "shaders/include/footprint.glsl";
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string exact = "  return log2(min(x, 1e30));";
  auto at = text.find(exact);
  ASSERT_NE(at, std::string::npos) << "safeLog2 changed; update this test";
  text.replace(at, exact.size(),
               "  x = min(x, 1e18);\n  int e;\n  float m = frexp(x * x, e);\n"
               "  return 0.5 * (float(e - 1) + (2.0 * m - 1.0));");
  dir.write("shaders/include/footprint.glsl", text);
  auto scene_file = dir.write("plane.json", scene(R"({"pattern": "checkerboard", "size": [256, 256], "cells": 16})",
                                                  kPlane, kHorizon));
  auto psnr = [&](const std::string& shader_dir, const std::string& name) {
    auto json_path = dir / (name + ".json");
    auto r = runCli((shader_dir.empty() ? "" : "--shader-dir '" + shader_dir + "' ") + "compare '" +
                    scene_file.string() + "' --filter trilinear -o '" + (dir / name).string() + "' --json '" +
                    json_path.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream f(json_path);
    auto report = nlohmann::json::parse(f);
    const auto& v = report.at(0).at("psnr");
    return v.is_string() ? 1e9 : v.get<double>();
  };
  double exact_log2 = psnr("", "exact"), lavapipe_log2 = psnr((dir / "shaders").string(), "approx");
  EXPECT_LT(exact_log2, 80.0);
  EXPECT_GT(lavapipe_log2, 120.0) << "with exact log2: " << exact_log2 << " dB";
}

}  // namespace
}  // namespace tf::test
