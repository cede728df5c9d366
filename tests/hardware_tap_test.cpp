// The hwtap-* modes (our level, probe placement and weights; each probe a hardware trilinear
// lookup): each shader against its CPU twin within the sampler's fixed-point precision, the
// anisotropic mode against the texel-fetch aniso-16, and the probe rule: one probe for an
// isotropic pixel, and no seam where the probe count changes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "eval/image_metrics.h"
#include "filter_twin_util.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "twin_scenes.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

const std::vector<std::string> kHwtap2dModes = {"hwtap-trilinear", "hwtap-aniso-4", "hwtap-aniso-16", "hwtap-line",
                                                "hwtap-ewa"};

std::vector<TwinCase> hwtapCases() { return twinCases(kHwtap2dModes, {"hwtap-trilinear"}); }

class HardwareTapTwinTest : public VulkanTest, public ::testing::WithParamInterface<TwinCase> {};

TEST_P(HardwareTapTwinTest, ShaderMatchesCpuTwinWithinTheSamplersPrecision) {
  const TwinCase& c = GetParam();
  TempDir dir;
  SceneDesc scene = loadSceneFile(dir.write(std::string(c.name) + ".json", c.scene));
  // A hardware probe's position may be off by 2^-subTexelPrecisionBits of a texel, which moves a
  // probe of a texture with values in [0, 1] by at most that much, and a weighted mean of probes
  // no further; plus the fp32-vs-fp64 allowance of the texel-fetch twins. Vulkan would also let
  // the level weight be off by 2^-mipmapPrecisionBits (1/16 on lavapipe), but lavapipe's is finer:
  // the largest difference over these scenes is 0.0012.
  const auto& limits = device().properties().limits;
  const double tolerance = std::ldexp(1.0, -int(limits.subTexelPrecisionBits)) + 1e-3;
  for (const auto& mode : c.modes) {
    SCOPED_TRACE(mode);
    TwinComparison r = compareWithTwin(device(), shaders(), scene, mode, tolerance);
    EXPECT_GT(r.pixels, 500);
    EXPECT_EQ(r.non_finite, 0) << "NaN/Inf where the coordinate was finite";
    EXPECT_LE(r.outside, std::max(1, r.pixels / 500)) << "worst difference " << r.worst;
    EXPECT_LT(r.max_error, tolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, HardwareTapTwinTest, ::testing::ValuesIn(hwtapCases()),
                         [](const testing::TestParamInfo<TwinCase>& info) { return std::string(info.param.name); });

TEST(HardwareTapModes, NamesParseToCustomModesWithHardwareTaps) {
  auto aniso = parseFilterMode("hwtap-aniso-8");
  ASSERT_TRUE(aniso);
  EXPECT_EQ(aniso->family(), FilterFamily::Custom);
  EXPECT_EQ(aniso->kind(), FilterKind::HwTapAniso);
  EXPECT_EQ(aniso->traits().sampler.levels, SamplerLevels::Unclamped);
  EXPECT_EQ(aniso->max_anisotropy, 8);
  EXPECT_EQ(parseFilterMode("aniso-8")->kind(), FilterKind::Aniso);
  EXPECT_EQ(parseFilterMode("aniso-8")->traits().sampler.levels, SamplerLevels::Level0);
  EXPECT_EQ(hardwarePartner(*parseFilterMode("hwtap-trilinear"))->name, "hw-trilinear");
  EXPECT_EQ(hardwarePartner(*aniso)->name, "hw-aniso-8");
  EXPECT_FALSE(hardwarePartner(*parseFilterMode("hwtap-line")));
  for (const char* name : {"hwtap-nearest", "hwtap-sat", "hwtap-aniso-1", "hwtap-aniso-17", "hwtap-", "hw-hwtap-line"})
    EXPECT_FALSE(parseFilterMode(name)) << name;
}

class HardwareTapTest : public VulkanTest {};

TEST_F(HardwareTapTest, AnisoIsCloseToTheTexelFetchAniso16) {
  // Same level, nearly the same kernel (Feline's segment of length major - minor against n probes
  // over the major axis), hardware probes: close to aniso-16, much closer than hw-aniso-16 is.
  TempDir dir;
  SceneDesc scene = loadSceneFile(dir.write("s.json", twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera)));
  std::vector<FilterMode> modes = {*parseFilterMode("aniso-16"), *parseFilterMode("hwtap-aniso-16"),
                                   *parseFilterMode("hw-aniso-16")};
  SceneRenderer renderer(device(), shaders(), scene, modes);
  RenderedImage texel_fetch = renderer.render(modes[0]);
  ImageMetrics taps = compareImages(texel_fetch.rgba, renderer.render(modes[1]).rgba);
  ImageMetrics hardware = compareImages(texel_fetch.rgba, renderer.render(modes[2]).rgba);
  EXPECT_GT(taps.psnr, 40.0);  // measured 47.4 dB
  EXPECT_GT(taps.psnr, hardware.psnr + 10.0) << "hw-aniso-16 vs aniso-16: " << hardware.psnr << " dB";  // 28.0
}

// A 64x64 texture of random values with a 2x2 box mip chain, repeat wrap.
CpuTexture randomHwtapTexture() {
  CpuTexture t;
  t.dimension = 2;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  std::vector<glm::dvec4> level(64 * 64);
  for (auto& v : level) v = {value(rng), value(rng), value(rng), 1};
  for (int size = 64;; size /= 2) {
    t.sizes.push_back({size, size, 1});
    t.levels.push_back(level);
    if (size == 1) break;
    std::vector<glm::dvec4> next(size / 2 * size / 2);
    for (int y = 0; y < size / 2; ++y)
      for (int x = 0; x < size / 2; ++x)
        next[y * size / 2 + x] = 0.25 * (level[2 * y * size + 2 * x] + level[2 * y * size + 2 * x + 1] +
                                         level[(2 * y + 1) * size + 2 * x] + level[(2 * y + 1) * size + 2 * x + 1]);
    level = next;
  }
  return t;
}

// An ellipse of these semi-axes (texels of level 0), its major axis at 0.35 rad.
CpuFootprint footprint(double major, double minor) {
  const double c = std::cos(0.35), s = std::sin(0.35);
  return {{0.41, 0.57, 0}, {major * c, major * s, 0}, {-minor * s, minor * c, 0}};
}

TEST(HardwareTapProbes, IsotropicPixelTakesOneProbeAndTheCountFollowsTheAnisotropy) {
  EXPECT_EQ(hardwareTapAnisoProbeCount(4, 4, 16), 1);
  EXPECT_EQ(hardwareTapAnisoProbeCount(4.99, 4, 16), 1) << "major below 1.25 minor: one probe";
  EXPECT_EQ(hardwareTapAnisoProbeCount(5.2, 4, 16), 3) << "the end probes have entered";
  EXPECT_EQ(hardwareTapAnisoProbeCount(12, 4, 16), 3) << "ratio 3: centre and the lattice points one minor away";
  EXPECT_EQ(hardwareTapAnisoProbeCount(13.2, 4, 16), 5);
  EXPECT_EQ(hardwareTapAnisoProbeCount(64, 4, 16), 17);
  EXPECT_EQ(hardwareTapAnisoProbeCount(1000, 4, 16), 17) << "the minor is widened to major / 16";
  EXPECT_EQ(hardwareTapAnisoProbeCount(1000, 4, 4), 5);
  // The one probe of a circle is the trilinear probe at the minor axis' level.
  CpuTexture t = randomHwtapTexture();
  LodParams lod;
  glm::dvec4 one = cpuHardwareTapAniso(t, footprint(3, 3), lod, 16);
  glm::dvec4 trilinear = mipLinear(t, footprint(3, 3).coord, std::log2(3.0));
  EXPECT_NEAR(one.x, trilinear.x, 1e-12);
}

// The largest change of the filtered value between neighbouring steps of a sweep of the major
// semi-axis from 1.2 to 9.8 times the minor.
template <typename Filter>
double largestStep(Filter filter, int steps) {
  const double minor = 2.3;
  double worst = 0;
  glm::dvec4 previous = filter(footprint(1.2 * minor, minor));
  for (int i = 1; i <= steps; ++i) {
    double ratio = 1.2 + (9.8 - 1.2) * i / steps;
    glm::dvec4 v = filter(footprint(ratio * minor, minor));
    worst = std::max(worst, glm::length(glm::dvec3(v - previous)));
    previous = v;
  }
  return worst;
}

TEST(HardwareTapProbes, CountChangesWithoutASeam) {
  // A continuous filter's largest step shrinks with the step size; a seam (a jump where the probe
  // count changes) does not. The texel-fetch aniso-16 spreads ceil(major/minor) probes over the
  // major axis and jumps where the count changes: the test sees that.
  CpuTexture t = randomHwtapTexture();
  LodParams lod;
  auto taps = [&](const CpuFootprint& f) { return cpuHardwareTapAniso(t, f, lod, 16); };
  auto ewa = [&](const CpuFootprint& f) { return cpuHardwareTapEwa(t, f, lod, 16); };
  auto texel_fetch = [&](const CpuFootprint& f) { return cpuAniso(t, f, lod, 16); };
  for (auto [name, coarse, fine] : {std::tuple{"hwtap-aniso-16", largestStep(taps, 2000), largestStep(taps, 16000)},
                                    std::tuple{"hwtap-ewa", largestStep(ewa, 2000), largestStep(ewa, 16000)}}) {
    SCOPED_TRACE(name);
    EXPECT_LT(fine, 0.25 * coarse) << "largest step " << coarse << " at 2000 steps, " << fine << " at 16000";
  }
  double coarse = largestStep(texel_fetch, 2000), fine = largestStep(texel_fetch, 16000);
  EXPECT_GT(fine, 0.5 * coarse) << "aniso-16 is expected to jump where its probe count changes";
}

}  // namespace
}  // namespace tf::test
