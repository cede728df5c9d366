// Every custom filter mode against its CPU twin, pixel by pixel, on scenes that cover
// magnification, minification, a plane to the horizon, the repeat seam, mirrored and clamped
// wrap, odd-sized and 1x1 textures, 1D and 3D textures, and affine interpolation.
#include <gtest/gtest.h>

#include "filter_twin_util.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

struct TwinCase {
  const char* name;
  std::string scene;  // JSON
  std::vector<std::string> modes;
};

std::string sceneJson(const std::string& texture, const std::string& objects, const std::string& camera,
                      const std::string& extra = "") {
  return R"({"image": {"width": 96, "height": 72}, "camera": )" + camera + R"(, "textures": {"t": )" + texture +
         R"(}, "objects": )" + objects + R"(, )" + extra + R"("filters": ["nearest"]})";
}

const std::string kChecker = R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8, "color_space": "srgb"})";
const std::string kNoise = R"({"pattern": "noise", "size": [61, 37], "cells": 4, "color_space": "srgb"})";
const std::string kPlane = R"([{"shape": "plane", "texture": "t", "transform": {"scale": [10, 1, 10]}, "uv_scale": [8, 8]}])";
const std::string kHorizonCamera = R"({"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05})";
const std::string kQuadCamera = R"({"position": [0, 0, 2.2], "target": [0, 0, 0], "fov_y": 60})";
// The registry's texel-fetch custom modes (each aniso row at N = 4 and 16): a new row is
// checked against its twin here without being named.
std::vector<std::string> twinModes(bool two_dimensional) {
  std::vector<std::string> names;
  for (const auto& row : builtInFilterModeRows()) {
    if (row->family != FilterFamily::Custom || row->sampler.levels == SamplerLevels::Unclamped) continue;
    if (row->two_dimensional_only && !two_dimensional) continue;
    if (row->takes_anisotropy) {
      names.push_back(row->name + "-4");
      names.push_back(row->name + "-16");
    } else {
      names.push_back(row->name);
    }
  }
  return names;
}
const std::vector<std::string> k2dModes = twinModes(true);
const std::vector<std::string> kAnyDimModes = twinModes(false);

std::vector<TwinCase> cases() {
  return {
      {"HorizonPlane", sceneJson(kChecker, kPlane, kHorizonCamera), k2dModes},
      {"Magnification",
       sceneJson(R"({"pattern": "noise", "size": [8, 8], "cells": 2})", R"([{"shape": "quad", "texture": "t"}])",
                 kQuadCamera),
       k2dModes},
      {"MinifiedTiltedQuad",
       sceneJson(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [6, 3], "transform": {"rotate": [-50, 20, 0]}}])",
                 kQuadCamera),
       k2dModes},
      {"RepeatSeam",
       sceneJson(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [1.5, 1.5], "uv_offset": [-0.75, -0.75]}])",
                 kQuadCamera),
       k2dModes},
      {"MirroredWrap",
       sceneJson(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [3, 3], "uv_offset": [-1, -1], "transform": {"rotate": [-40, 0, 0]}}])",
                 kQuadCamera, R"("sampler": {"wrap": "mirrored_repeat"},)"),
       k2dModes},
      {"ClampToEdgeAndBorder",
       sceneJson(kNoise, R"([{"shape": "quad", "texture": "t", "uv_scale": [2, 2], "uv_offset": [-0.5, -0.5], "transform": {"rotate": [-40, 0, 0]}}])",
                 kQuadCamera, R"("sampler": {"wrap": ["clamp_to_edge", "clamp_to_border"], "border_color": "opaque_white"},)"),
       k2dModes},
      {"OneTexelTexture",
       sceneJson(R"({"pattern": "checkerboard", "size": [1, 1], "color_a": [0.2, 0.4, 0.6]})", kPlane, kHorizonCamera),
       k2dModes},
      {"LodBiasAndClamp",
       sceneJson(kChecker, kPlane, kHorizonCamera, R"("sampler": {"lod_bias": 1.5, "max_lod": 4},)"),
       k2dModes},
      {"AnalyticDerivatives", sceneJson(kChecker, kPlane, kHorizonCamera, R"("derivatives": "analytic",)"), k2dModes},
      {"AffineInterpolation", sceneJson(kChecker, kPlane, kHorizonCamera, R"("interpolation": "affine",)"), k2dModes},
      {"OneDimensionalRamp",
       sceneJson(R"({"pattern": "ramp", "size": [100], "stops": [{"position": 0, "color": [0, 0, 0]}, {"position": 1, "color": [1, 0.5, 0.2]}]})",
                 kPlane, kHorizonCamera),
       kAnyDimModes},
      {"SolidTexture",
       sceneJson(R"({"pattern": "noise", "size": [16, 16, 16], "cells": 2})",
                 R"([{"shape": "sphere", "texture": "t", "uv_scale": [0.7, 0.7, 0.7]}])",
                 R"({"position": [0, 0.5, 2.4], "target": [0, 0, 0], "fov_y": 60})"),
       kAnyDimModes},
  };
}

// GoogleTest prints a parameter into the CTest name; its name keeps the name stable from run to run.
void PrintTo(const TwinCase& c, std::ostream* os) { *os << c.name; }

class CustomFilterTwinTest : public VulkanTest, public ::testing::WithParamInterface<TwinCase> {};

TEST_P(CustomFilterTwinTest, ShaderMatchesCpuTwin) {
  const TwinCase& c = GetParam();
  TempDir dir;
  SceneDesc scene = loadSceneFile(dir.write(std::string(c.name) + ".json", c.scene));
  for (const auto& mode : c.modes) {
    SCOPED_TRACE(mode);
    // fp32 on the device against fp64 here, from the same G-buffer inputs. A texel boundary or a
    // level boundary within float rounding of the coordinate flips a few pixels: allow 0.2%.
    TwinComparison r = compareWithTwin(device(), shaders(), scene, mode, 2e-3);
    EXPECT_GT(r.pixels, 500);
    EXPECT_EQ(r.non_finite, 0) << "NaN/Inf where the coordinate was finite";
    EXPECT_LE(r.unbounded, r.pixels / 20) << "pixels without a finite coordinate";
    EXPECT_LE(r.outside, std::max(1, r.pixels / 500)) << "worst difference " << r.worst;
    EXPECT_LT(r.max_error, 2e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, CustomFilterTwinTest, ::testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<TwinCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tf::test
