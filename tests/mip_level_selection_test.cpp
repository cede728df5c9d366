// Level selection of the custom modes, seen directly: a texture whose stored MIP levels are each
// one solid colour (red = 20 * level / 255, loaded as pre-made levels) turns every pixel's red
// channel into the level of detail the mode used, because bilinear reconstruction of a constant
// level returns that constant and the blend of two levels is linear in lambda. Each mode's
// lambda, read back this way, must be the lecture's formula evaluated in double precision on the
// pixel's derivatives (from the G-buffer pass): trilinear the longer edge, line the shorter edge
// (raised where its probe cap binds), aniso-N the ellipse's minor axis widened to major/N.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

#include "eval/gbuffer_pass.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

constexpr int kSize = 512;  // level 0: 512x512, 10 levels
constexpr int kLevels = 10;
constexpr double kStep = 20;  // red of level L: 20 L (8-bit)

void writeSolidLevels(const std::filesystem::path& path) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  for (int l = 0; l < kLevels; ++l) {
    int s = std::max(1, kSize >> l);
    OIIO::ImageSpec spec(s, s, 4, OIIO::TypeDesc::UINT8);
    spec.tile_width = spec.tile_height = 64;
    spec.attribute("textureformat", "Plain Texture");
    auto append = out->supports("mipmap") ? OIIO::ImageOutput::AppendMIPLevel : OIIO::ImageOutput::AppendSubimage;
    ASSERT_TRUE(out->open(path.string(), spec, l == 0 ? OIIO::ImageOutput::Create : append)) << out->geterror();
    std::vector<uint8_t> pixels;
    for (int i = 0; i < s * s; ++i) pixels.insert(pixels.end(), {uint8_t(kStep * l), 90, 200, 255});
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data())) << out->geterror();
  }
  ASSERT_TRUE(out->close());
}

double clampLevel(double lambda) { return std::clamp(lambda, 0.0, double(kLevels - 1)); }
double log2Safe(double x) { return std::log2(std::clamp(x, 1e-30, 1e30)); }

// The formulas, written out here from the modes' documentation (not through the CPU twins).
double trilinearLevel(glm::dvec2 dx, glm::dvec2 dy) {
  return clampLevel(log2Safe(std::max(glm::length(dx), glm::length(dy))));
}
double lineLevel(glm::dvec2 dx, glm::dvec2 dy) {
  double shorter = std::min(glm::length(dx), glm::length(dy)), longer = std::max(glm::length(dx), glm::length(dy));
  double lambda = clampLevel(log2Safe(shorter));
  if (std::ceil(longer / std::exp2(lambda)) > 32) lambda = clampLevel(log2Safe(longer / 32));  // LINE_MAX_PROBES
  return lambda;
}
double anisoLevel(glm::dvec2 dx, glm::dvec2 dy, int n) {
  // Singular values of the Jacobian [dx dy].
  double m00 = dx.x * dx.x + dy.x * dy.x, m01 = dx.x * dx.y + dy.x * dy.y, m11 = dx.y * dx.y + dy.y * dy.y;
  double major = std::sqrt(0.5 * (m00 + m11) + std::sqrt(0.25 * (m00 - m11) * (m00 - m11) + m01 * m01));
  double minor = major > 0 ? std::abs(dx.x * dy.y - dx.y * dy.x) / major : 0;
  return clampLevel(log2Safe(std::max(minor, major / n)));
}

class MipLevelSelectionTest : public VulkanTest {
 protected:
  struct Result {
    int pixels = 0;
    int wrong = 0;  // |measured - formula| > kTolerance
    double worst = 0;
    double min_level = 1e9, max_level = -1e9;
    int far_from_trilinear = 0;  // formula differs from trilinear's by more than one level
  };
  static constexpr double kTolerance = 0.01;

  Result run(const std::string& mode_name, double (*formula)(glm::dvec2, glm::dvec2, int), int n) {
    TempDir dir;
    writeSolidLevels(dir / "levels.tif");
    auto scene = parseSceneText(R"({"image": {"width": 128, "height": 96},
      "camera": {"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05},
      "textures": {"levels": {"type": "file", "path": "levels.tif", "color_space": "linear"}},
      "objects": [{"shape": "plane", "texture": "levels", "uv_scale": [4, 4],
                   "transform": {"rotate": [0, 25, 0], "scale": [10, 1, 10]}}],
      "filters": [")" + mode_name + R"("]})",
                                dir / "scene.json");
    FilterMode mode = *parseFilterMode(mode_name);
    SceneRenderer renderer(device(), shaders(), scene, {mode});
    RenderedImage image = renderer.render(mode);
    GBuffer g = renderGBuffer(renderer);
    Result r;
    for (uint32_t y = 0; y < g.height; ++y)
      for (uint32_t x = 0; x < g.width; ++x) {
        if (g.object(x, y) < 0) continue;
        glm::dvec2 dx(g.at(g.dx, x, y)), dy(g.at(g.dy, x, y));
        double want = formula(dx, dy, n);
        double got = double(image.pixel(x, y).r) * 255.0 / kStep;
        ++r.pixels;
        double error = std::abs(got - want);
        r.worst = std::max(r.worst, error);
        if (error > kTolerance) ++r.wrong;
        r.min_level = std::min(r.min_level, want);
        r.max_level = std::max(r.max_level, want);
        if (std::abs(want - trilinearLevel(dx, dy)) > 1.0) ++r.far_from_trilinear;
      }
    return r;
  }
};

double trilinearFormula(glm::dvec2 dx, glm::dvec2 dy, int) { return trilinearLevel(dx, dy); }
double lineFormula(glm::dvec2 dx, glm::dvec2 dy, int) { return lineLevel(dx, dy); }
double anisoFormula(glm::dvec2 dx, glm::dvec2 dy, int n) { return anisoLevel(dx, dy, n); }

void expectFormula(const char* mode, const auto& r, bool differs_from_trilinear) {
  SCOPED_TRACE(mode);
  EXPECT_GT(r.pixels, 4000);
  EXPECT_LE(r.wrong, r.pixels / 1000) << "worst |lambda - formula| " << r.worst;
  EXPECT_LT(r.min_level, 0.5) << "the scene reaches magnification";
  // (The line's shorter-edge level peaks at 4.3 with lavapipe's derivatives, 3.76 with
  // SwiftShader's: 13x minification either way.)
  EXPECT_GT(r.max_level, 3.5) << "and strong minification";
  // A mode picking another mode's level would fail above: the formulas differ on this scene.
  if (differs_from_trilinear) EXPECT_GT(r.far_from_trilinear, r.pixels / 20);
}

TEST_F(MipLevelSelectionTest, TrilinearUsesTheLongerEdge) {
  expectFormula("trilinear", run("trilinear", trilinearFormula, 0), false);
}

TEST_F(MipLevelSelectionTest, LineUsesTheShorterEdgeUntilItsProbeCap) {
  expectFormula("line", run("line", lineFormula, 0), true);
}

TEST_F(MipLevelSelectionTest, AnisoUsesTheMinorAxisClampedToMajorOverN) {
  expectFormula("aniso-16", run("aniso-16", anisoFormula, 16), true);
  // With N = 2 the clamp major/N binds on most of a receding plane (the level is then within one
  // level of the major axis's), so it is checked against the formula but not required to differ.
  expectFormula("aniso-2", run("aniso-2", anisoFormula, 2), false);
}

}  // namespace
}  // namespace tf::test
