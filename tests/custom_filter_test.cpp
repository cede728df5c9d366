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

std::vector<TwinCase> customCases() { return twinCases(kCustom2dModes, kAnyDimModes); }

class CustomFilterTwinTest : public VulkanTest, public ::testing::WithParamInterface<TwinCase> {};

TEST_P(CustomFilterTwinTest, ShaderMatchesCpuTwin) {
  const TwinCase& c = GetParam();
  TempDir dir;
  SceneDesc scene = loadSceneFile(dir.write(std::string(c.name) + ".json", c.scene));
  for (const auto& mode : c.modes) {
    SCOPED_TRACE(mode);
    if (!runsHere(mode)) continue;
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
