// Every custom filter mode against its CPU twin, pixel by pixel, on scenes that cover
// magnification, minification, a plane to the horizon, the repeat seam, mirrored and clamped
// wrap, odd-sized and 1x1 textures, 1D and 3D textures, and affine interpolation.
#include <gtest/gtest.h>

#include "filter_twin_util.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "twin_scenes.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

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
const std::vector<std::string> kCustom2dModes = twinModes(true);
const std::vector<std::string> kAnyDimModes = twinModes(false);

std::vector<TwinCase> customCases() {
  return {
      {"HorizonPlane", twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera), kCustom2dModes},
      {"Magnification",
       twinSceneJson(R"({"pattern": "noise", "size": [8, 8], "cells": 2})", R"([{"shape": "quad", "texture": "t"}])",
                     kTwinQuadCamera),
       kCustom2dModes},
      {"MinifiedTiltedQuad",
       twinSceneJson(
           kTwinNoise,
           R"([{"shape": "quad", "texture": "t", "uv_scale": [6, 3], "transform": {"rotate": [-50, 20, 0]}}])",
           kTwinQuadCamera),
       kCustom2dModes},
      {"RepeatSeam",
       twinSceneJson(kTwinNoise,
                     R"([{"shape": "quad", "texture": "t", "uv_scale": [1.5, 1.5], "uv_offset": [-0.75, -0.75]}])",
                     kTwinQuadCamera),
       kCustom2dModes},
      {"MirroredWrap",
       twinSceneJson(
           kTwinNoise,
           R"([{"shape": "quad", "texture": "t", "uv_scale": [3, 3], "uv_offset": [-1, -1], "transform": {"rotate": [-40, 0, 0]}}])",
           kTwinQuadCamera, R"("sampler": {"wrap": "mirrored_repeat"},)"),
       kCustom2dModes},
      {"ClampToEdgeAndBorder",
       twinSceneJson(
           kTwinNoise,
           R"([{"shape": "quad", "texture": "t", "uv_scale": [2, 2], "uv_offset": [-0.5, -0.5], "transform": {"rotate": [-40, 0, 0]}}])",
           kTwinQuadCamera,
           R"("sampler": {"wrap": ["clamp_to_edge", "clamp_to_border"], "border_color": "opaque_white"},)"),
       kCustom2dModes},
      {"OneTexelTexture",
       twinSceneJson(R"({"pattern": "checkerboard", "size": [1, 1], "color_a": [0.2, 0.4, 0.6]})", kTwinPlane,
                     kTwinHorizonCamera),
       kCustom2dModes},
      {"LodBiasAndClamp",
       twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera, R"("sampler": {"lod_bias": 1.5, "max_lod": 4},)"),
       kCustom2dModes},
      {"AnalyticDerivatives",
       twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera, R"("derivatives": "analytic",)"), kCustom2dModes},
      {"AffineInterpolation",
       twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera, R"("interpolation": "affine",)"), kCustom2dModes},
      {"OneDimensionalRamp",
       twinSceneJson(
           R"({"pattern": "ramp", "size": [100], "stops": [{"position": 0, "color": [0, 0, 0]}, {"position": 1, "color": [1, 0.5, 0.2]}]})",
           kTwinPlane, kTwinHorizonCamera),
       kAnyDimModes},
      {"SolidTexture",
       twinSceneJson(R"({"pattern": "noise", "size": [16, 16, 16], "cells": 2})",
                     R"([{"shape": "sphere", "texture": "t", "uv_scale": [0.7, 0.7, 0.7]}])",
                     R"({"position": [0, 0.5, 2.4], "target": [0, 0, 0], "fov_y": 60})"),
       kAnyDimModes},
  };
}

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

INSTANTIATE_TEST_SUITE_P(Scenes, CustomFilterTwinTest, ::testing::ValuesIn(customCases()),
                         [](const testing::TestParamInfo<TwinCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tf::test
