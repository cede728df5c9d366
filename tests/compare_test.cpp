// `texfilter compare`: every custom mode against its hardware twin through the compare
// criterion on scenes covering magnification, minification, the horizon, the repeat seam,
// mirrored and clamped wrap, odd-sized and 1x1 textures, 1D and 3D textures and affine
// interpolation; the bound itself; and the command's exit codes.
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "eval/compare.h"
#include "eval/heat_map.h"
#include "eval/sampler_tolerance.h"
#include "junit_reader.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

std::string pairScene(const std::string& texture, const std::string& objects, const std::string& camera,
                      const std::string& extra = "") {
  return R"({"image": {"width": 96, "height": 72}, "camera": )" + camera + R"(, "textures": {"t": )" + texture +
         R"(}, "objects": )" + objects + R"(, )" + extra + R"("filters": ["nearest", "bilinear", "nearest-mip-nearest",
         "linear-mip-nearest", "trilinear", "aniso-8", "hwtap-trilinear", "hwtap-aniso-8"]})";
}

const std::string kNoise = R"({"pattern": "noise", "size": [61, 37], "cells": 4})";
const std::string kPlane =
    R"([{"shape": "plane", "texture": "t", "transform": {"scale": [10, 1, 10]}, "uv_scale": [8, 8]}])";
const std::string kHorizon = R"({"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05})";
const std::string kFront = R"({"position": [0, 0, 2.2], "target": [0, 0, 0], "fov_y": 60})";

struct CompareCase {
  const char* name;
  std::string json;
};

// GoogleTest prints a parameter into the CTest name; its name keeps the name stable from run to run.
void PrintTo(const CompareCase& c, std::ostream* os) { *os << c.name; }

class CompareTest : public VulkanTest, public ::testing::WithParamInterface<CompareCase> {};

TEST_P(CompareTest, EveryPairPasses) {
  TempDir dir;
  SceneDesc s = loadSceneFile(dir.write("s.json", GetParam().json));
  auto modes = comparedModes(s);
  if (s.textures.begin()->second.dimension != 2)
    modes.erase(std::remove_if(modes.begin(), modes.end(), [](const FilterMode& m) { return m.twoDimensionalOnly(); }),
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
        CompareCase{"Horizon",
                    pairScene(R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8})", kPlane, kHorizon)},
        CompareCase{"Magnification", pairScene(R"({"pattern": "noise", "size": [8, 8], "cells": 2})",
                                               R"([{"shape": "quad", "texture": "t"}])", kFront)},
        CompareCase{"Minification", pairScene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [6, 3],
                                                      "transform": {"rotate": [-50, 20, 0]}}])",
                                              kFront)},
        CompareCase{"RepeatSeam", pairScene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [1.5, 1.5],
                                                    "uv_offset": [-0.75, -0.75]}])",
                                            kFront)},
        CompareCase{"MirroredRepeat", pairScene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [3, 3],
                                                        "uv_offset": [-1, -1], "transform": {"rotate": [-40, 0, 0]}}])",
                                                kFront, R"("sampler": {"wrap": "mirrored_repeat"},)")},
        CompareCase{
            "ClampToEdgeAndBorder",
            pairScene(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [2, 2], "uv_offset": [-0.5, -0.5],
                                      "transform": {"rotate": [-40, 0, 0]}}])",
                      kFront,
                      R"("sampler": {"wrap": ["clamp_to_edge", "clamp_to_border"], "border_color": "opaque_white"},)")},
        CompareCase{"OddSizedTexture",
                    pairScene(R"({"pattern": "noise", "size": [37, 23], "cells": 3})", kPlane, kHorizon)},
        CompareCase{"OneTexel", pairScene(R"({"pattern": "checkerboard", "size": [1, 1], "color_a": [0.3, 0.5, 0.7]})",
                                          kPlane, kHorizon)},
        CompareCase{"OneDimensional",
                    pairScene(R"({"pattern": "ramp", "size": [100], "stops": [{"position": 0, "color": [0, 0, 0]},
                             {"position": 1, "color": [1, 0.5, 0.2]}]})",
                              kPlane, kHorizon)},
        CompareCase{"SolidTexture", pairScene(R"({"pattern": "noise", "size": [16, 16, 16], "cells": 2})",
                                              R"([{"shape": "sphere", "texture": "t", "uv_scale": [0.7, 0.7, 0.7]}])",
                                              R"({"position": [0, 0.5, 2.4], "target": [0, 0, 0], "fov_y": 60})")},
        CompareCase{"Affine", pairScene(R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8})", kPlane,
                                        kHorizon, R"("interpolation": "affine",)")}),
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
  EXPECT_FALSE(range.contains(glm::vec4(level0), 2.0 / 255))
      << "level 0 value " << level0.r << " range " << range.lo.r << ".." << range.hi.r;
}

// The difference picture's scale comes from the data: the largest difference is on the scale
// (nothing clips), even far above 1 (HDR), and the scale is drawn under the picture.
TEST(DifferencePictureTest, TheScaleIsChosenFromTheDataSoNothingClips) {
  auto colour = [](const OIIO::ImageBuf& image, int x, int y) {
    float p[4];
    image.getpixel(x, y, p, 4);
    return std::array<int, 3>{int(std::lround(p[0] * 255)), int(std::lround(p[1] * 255)), int(std::lround(p[2] * 255))};
  };
  auto expected = [](double t) {
    std::array<float, 3> c = viridis(t);
    return std::array<int, 3>{int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)), int(std::lround(c[2] * 255))};
  };
  for (double peak : {0.003, 0.3, 100.0}) {
    SCOPED_TRACE(peak);
    std::vector<float> a(4 * 4 * 4, 0.0f), b = a;
    b[0 * 4 + 1] = float(peak);      // pixel (0, 0): the largest difference, in green
    b[1 * 4 + 2] = float(peak / 2);  // pixel (1, 0): half of it
    b[2 * 4 + 0] = std::nanf("");    // pixel (2, 0): not a number
    double scale = 0;
    int zoom = 0;
    OIIO::ImageBuf picture = linearDifferencePicture(a, b, 4, 4, "test", &scale, &zoom);
    EXPECT_GE(scale, peak);
    EXPECT_LE(scale, 2.5 * peak) << "the scale fits the data";
    ASSERT_GT(zoom, 1) << "a 4-pixel-wide picture is enlarged so that its caption fits";
    EXPECT_EQ(picture.spec().width, 4 * zoom);
    EXPECT_EQ(picture.spec().height, 4 * zoom + kColourBarHeight) << "the colour bar is drawn under the picture";
    auto at = [&](int x, int y) { return colour(picture, x * zoom + zoom / 2, y * zoom + zoom / 2); };
    EXPECT_EQ(at(0, 0), expected(peak / scale));
    EXPECT_EQ(colour(picture, zoom - 1, zoom - 1), expected(peak / scale)) << "a pixel is a zoom x zoom block";
    EXPECT_EQ(at(1, 0), expected(peak / 2 / scale));
    EXPECT_EQ(at(3, 3), expected(0.0));
    EXPECT_EQ(at(2, 0), (std::array<int, 3>{255, 0, 255})) << "NaN is shown, not hidden";
  }
  EXPECT_DOUBLE_EQ(niceScale(0.3), 0.5);
  EXPECT_DOUBLE_EQ(niceScale(0.02), 0.02);
  EXPECT_DOUBLE_EQ(niceScale(0.0021), 0.0025);
  EXPECT_DOUBLE_EQ(niceScale(0.0), 1.0);
}

TEST(CompareCommandTest, DifferenceImagesCarryTheirScaleAndFuzzyPairsAreMarked) {
  TempDir dir;
  auto scene_file = dir.write("plane.json", pairScene(kNoise, kPlane, kHorizon));
  auto json_file = dir / "r.json";
  auto r = runCli("compare '" + scene_file.string() + "' --filter nearest,trilinear,aniso-4 --size 80x60 -o '" +
                  (dir / "out").string() + "' --json '" + json_file.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream json_in(json_file);
  auto report = nlohmann::json::parse(json_in);
  EXPECT_EQ(report.at("format_version"), 1);
  EXPECT_NE(report.at("run").at("command").get<std::string>().find("--filter nearest,trilinear,aniso-4"),
            std::string::npos);
  ASSERT_EQ(report.at("results").size(), 3u);
  for (const auto& result : report.at("results")) {
    SCOPED_TRACE(result.dump());
    EXPECT_TRUE(result.at("psnr").is_number() || result.at("psnr").is_null()) << "a number, or null when identical";
    EXPECT_TRUE(result.at("rmse").is_number());
  }
  // nearest matches hw-nearest bit for bit on lavapipe: PSNR is infinite, written as null.
  if (report.at("run").at("driver").get<std::string>().find("llvmpipe") != std::string::npos)
    EXPECT_TRUE(report.at("results").at(0).at("psnr").is_null()) << report.at("results").at(0).dump();
  auto diff_in = OIIO::ImageInput::open((dir / "out" / "plane-aniso-4-vs-hw-diff.png").string());
  ASSERT_TRUE(diff_in);
  EXPECT_EQ(diff_in->spec().get_string_attribute("texfilter:mode"), "aniso-4 - hw-aniso-4");
  EXPECT_EQ(diff_in->spec().get_string_attribute("texfilter:scene"), "plane");
  std::istringstream lines(r.output);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.find("hw-aniso-4") != std::string::npos) {
      ++rows;
      EXPECT_NE(line.find("pass (fuzzy)"), std::string::npos) << line;
    } else if (line.find("hw-trilinear") != std::string::npos || line.find("hw-nearest") != std::string::npos) {
      ++rows;
      EXPECT_EQ(line.find("fuzzy"), std::string::npos) << "judged by the exact bound: " << line;
    }
  }
  EXPECT_EQ(rows, 2 + 1) << r.output;
  // The caption names both modes and is never cut: at 80x60 the picture is enlarged by a whole
  // factor until "max |aniso-4 - hw-aniso-4| of RGB, linear, max ..." fits.
  for (const char* name : {"plane-trilinear-vs-hw-diff.png", "plane-aniso-4-vs-hw-diff.png"}) {
    auto in = OIIO::ImageInput::open((dir / "out" / name).string());
    ASSERT_TRUE(in) << name;
    const int zoom = in->spec().width / 80;
    EXPECT_GE(zoom, 2) << name;
    EXPECT_EQ(in->spec().width, 80 * zoom) << name;
    EXPECT_EQ(in->spec().height, 60 * zoom + kColourBarHeight) << name << ": the picture and its colour bar";
    const std::string caption =
        std::string("max |") +
        (std::string(name).find("aniso") != std::string::npos ? "aniso-4 - hw-aniso-4" : "trilinear - hw-trilinear") +
        "| of RGB, linear, max 0.000";
    const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(caption, 13, "DejaVuSans");
    ASSERT_TRUE(box.defined()) << "the font is installed (fonts-dejavu-core)";
    EXPECT_LE(box.width() + 8, in->spec().width) << name << ": the caption fits";
  }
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
  auto scene_file = dir.write(
      "plane.json", pairScene(R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8})", kPlane, kHorizon));
  auto good = runCli("compare '" + scene_file.string() + "' --filter trilinear -o '" + (dir / "good").string() + "'");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  auto bad =
      runCli("--shader-dir '" + (dir / "shaders").string() + "' compare '" + scene_file.string() +
             "' --filter trilinear -o '" + (dir / "bad").string() + "' --json '" + (dir / "r.json").string() + "'");
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("trilinear vs hw-trilinear"), std::string::npos) << bad.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "bad/plane-trilinear-vs-hw-diff.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r.json"));
}

// --junit: one testcase per pair, read back by junitparser; a fuzzy pair's failure names the PSNR
// it measured beside its bound.
TEST(CompareCommandTest, JunitHasATestcasePerPairAndAFailingPsnrPairSaysWhatItMeasured) {
  TempDir dir;
  dir.write("mine.frag", R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/filter_v1.glsl"
vec4 filterTexture(Footprint f) { return 0.9 * mipLinear(f.coord, clampLod(lodFromLongerEdge(f))); }
)");
  const std::string declared = R"("filter_modes": {"mine": {"shader": "mine.frag", "needs": ["mip_chain"],
      "compare_with": "hw-trilinear", "min_psnr_db": 60}}, )";
  auto scene_file = dir.write("plane.json", pairScene(R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8})",
                                                      kPlane, kHorizon, declared));
  auto r = runCli("compare '" + scene_file.string() + "' --filter mine,trilinear -o '" + (dir / "out").string() +
                  "' --junit '" + (dir / "r.xml").string() + "'");
  ASSERT_EQ(r.exit_code, 1) << r.output;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.output, m, std::regex(R"(PSNR >= 60 dB \(the scene's bound\)\): measured ([0-9.]+) dB)")))
      << r.output;
  EXPECT_LT(std::stod(m[1]), 60.0);
  nlohmann::json x = readJunit(dir / "r.xml");
  ASSERT_FALSE(x.contains("error")) << x.dump();
  EXPECT_EQ(x.at("tests"), 2);
  EXPECT_EQ(x.at("failures"), 1);
  const auto& cases = x.at("suites").at(0).at("cases");
  ASSERT_EQ(cases.size(), 2u);
  for (const auto& c : cases) {
    if (c.at("name") == "trilinear vs hw-trilinear") {
      EXPECT_TRUE(c.at("results").empty()) << c.dump();
      continue;
    }
    EXPECT_EQ(c.at("name"), "mine vs hw-trilinear");
    ASSERT_EQ(c.at("results").size(), 1u);
    EXPECT_EQ(c.at("results")[0].at("type"), "psnr");
    EXPECT_NE(c.at("results")[0].at("message").get<std::string>().find("measured " + std::string(m[1]) + " dB"),
              std::string::npos);
    EXPECT_NE(c.at("results")[0].at("text").get<std::string>().find("plane-mine-vs-hw-diff.png"), std::string::npos);
  }
}

// A fact about lavapipe that docs/measurements.md states: its level of detail is 0.5 * log2~(rho^2), log2~ the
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
  const std::string exact = "  return log2(min(x, SAFE_LOG2_MAX));";
  auto at = text.find(exact);
  ASSERT_NE(at, std::string::npos) << "safeLog2 changed; update this test";
  text.replace(at, exact.size(),
               "  x = min(x, 1e18);\n  int e;\n  float m = frexp(x * x, e);\n"
               "  return 0.5 * (float(e - 1) + (2.0 * m - 1.0));");
  dir.write("shaders/include/footprint.glsl", text);
  auto scene_file = dir.write(
      "plane.json", pairScene(R"({"pattern": "checkerboard", "size": [256, 256], "cells": 16})", kPlane, kHorizon));
  auto psnr = [&](const std::string& shader_dir, const std::string& name) {
    auto json_path = dir / (name + ".json");
    auto r =
        runCli((shader_dir.empty() ? "" : "--shader-dir '" + shader_dir + "' ") + "compare '" + scene_file.string() +
               "' --filter trilinear -o '" + (dir / name).string() + "' --json '" + json_path.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream f(json_path);
    auto report = nlohmann::json::parse(f);
    const auto& v = report.at("results").at(0).at("psnr");
    return v.is_null() ? 1e9 : v.get<double>();  // null: identical
  };
  double exact_log2 = psnr("", "exact"), lavapipe_log2 = psnr((dir / "shaders").string(), "approx");
  EXPECT_LT(exact_log2, 80.0);
  EXPECT_GT(lavapipe_log2, 120.0) << "with exact log2: " << exact_log2 << " dB";
}

}  // namespace
}  // namespace tf::test
