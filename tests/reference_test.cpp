// The ground truth (shaders/include/reference_pixel.glsl, eval/reference): a constant texture gives the
// constant; a magnified checker gives the texel colours at their centres (exactly the box
// integral of the bilinear reconstruction); a tilted quad matches a CPU integral through the
// camera's exact inverse projection; K and 4K samples agree far better than a filter does; and an
// offset of whole wrap periods changes nothing; and at magnification, minification and a grazing
// angle the error against an exact fp64 integral is within the sampling noise (unbiased), for the
// row integrals and for the area samples alike; under perspective with the rows' weight varying
// along them (a yawed quad) against an fp64 quadrature through the forward projection; the
// row-prefix table matches an fp64 CPU prefix of the texels; and the rows converge far better
// than the area samples on a minified noise, and no slower on a grazing grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iostream>

#include <glm/gtc/matrix_transform.hpp>

#include "cli/scene_overrides.h"
#include "eval/gbuffer_pass.h"
#include "eval/reference.h"
#include "filters/cpu_texture.h"
#include "reference_types.h"
#include "render/camera.h"
#include "render/mesh.h"
#include "render/scene_renderer.h"
#include "row_prefix_types.h"
#include "scene/scene_parser.h"
#include "texture/row_prefix_builder.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

// A pixel whose 3x3 neighbourhood is all object 0: the reference extends the pixel's own triangle
// plane past edges, so the tests compare interior pixels only.
bool interiorPixel(const GBuffer& g, uint32_t x, uint32_t y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (g.object(x + dx, y + dy) != 0) return false;
  return true;
}

SceneDesc sceneFrom(const std::string& text) { return parseSceneText(text, "test.json"); }

class ReferenceTest : public VulkanTest {
 protected:
  ReferenceImage reference(SceneRenderer& renderer, uint32_t min_samples = 64, bool area_only = false,
                           bool rows_always = false, uint32_t max_axis = ReferenceOptions{}.max_axis) {
    GBuffer g = renderGBuffer(renderer);
    ReferenceOptions options;
    options.min_samples = min_samples;
    options.max_axis = max_axis;
    options.area_only = area_only;
    options.rows_always = rows_always;
    options.rows_at_any_scale = true;  // these scenes are small: the rows' fixed costs would drop them
    return renderReference(renderer, g, options);
  }
  // Covered pixels whose K-sample estimate differs from the area samples' (the same seeds give the
  // same area samples): the pixels the rows took.
  std::vector<bool> rowPixelMask(SceneRenderer& renderer, const ReferenceImage& rows) {
    ReferenceImage area = reference(renderer, rows.min_axis * rows.min_axis, true);
    std::vector<bool> mask = coverageMask(renderGBuffer(renderer));
    for (size_t p = 0; p < mask.size(); ++p)
      mask[p] = mask[p] && std::memcmp(&rows.first_pass[p * 4], &area.first_pass[p * 4], 3 * sizeof(float)) != 0;
    return mask;
  }
  size_t rowPixels(SceneRenderer& renderer, const ReferenceImage& rows) {
    std::vector<bool> mask = rowPixelMask(renderer, rows);
    return size_t(std::count(mask.begin(), mask.end(), true));
  }
  static glm::dvec3 rgb(const std::vector<float>& image, uint32_t width, uint32_t x, uint32_t y) {
    const float* p = &image[(size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2]};
  }
  // The reference against an exact integral over the interior pixels, every second row and every
  // third column (`visit` sees each of them first): its RMS error, its own K vs 4K noise there and
  // its mean signed error.
  struct AgainstExact {
    double rms = 0, noise = 0, mean_signed = 0;
    int checked = 0;
  };
  template <class Exact, class Visit>
  static AgainstExact againstExact(const GBuffer& g, const ReferenceImage& ref, const Exact& exact, Visit visit) {
    double error_sq = 0, noise_sq = 0, signed_sum = 0;
    AgainstExact a;
    for (uint32_t y = 1; y + 1 < g.height; y += 2)
      for (uint32_t x = 1; x + 1 < g.width; x += 3) {
        if (!interiorPixel(g, x, y)) continue;
        visit(x, y);
        glm::dvec3 e = rgb(ref.rgba, ref.width, x, y) - exact.at(x, y);
        glm::dvec3 n = rgb(ref.first_pass, ref.width, x, y) - rgb(ref.rgba, ref.width, x, y);
        error_sq += glm::dot(e, e);
        noise_sq += glm::dot(n, n);
        signed_sum += e.x + e.y + e.z;
        ++a.checked;
      }
    if (a.checked == 0) return a;
    a.rms = std::sqrt(error_sq / (3.0 * a.checked));
    a.noise = std::sqrt(noise_sq / (3.0 * a.checked));
    a.mean_signed = signed_sum / (3.0 * a.checked);
    return a;
  }
  // Unbiased: the error no larger than the reference's own sampling noise (the 4K estimate's error
  // is about 0.58x the K vs 4K difference; a bias adds to it), the mean signed error within the
  // noise of a mean.
  static void expectUnbiased(const AgainstExact& a) {
    EXPECT_LT(a.rms, a.noise + 1e-5) << "error " << a.rms << " against K vs 4K " << a.noise;
    EXPECT_LT(std::abs(a.mean_signed), 3.0 * a.rms / std::sqrt(a.checked) + 1e-6);
  }
};

TEST_F(ReferenceTest, ConstantTextureGivesTheConstant) {
  // Minification to the horizon, magnification up close, and a clamped border that is the same colour.
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 80, "height": 60},
    "camera": {"position": [0, 0.3, 2], "target": [0, 0, -10], "fov_y": 70, "near": 0.05},
    "textures": {"c": {"pattern": "checkerboard", "size": [37, 19], "format": "rgba32f", "color_space": "linear",
                       "color_a": [0.25, 0.5, 0.75], "color_b": [0.25, 0.5, 0.75]}},
    "objects": [{"shape": "plane", "texture": "c", "transform": {"scale": [30, 1, 30]}, "uv_scale": [40, 40]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  ReferenceImage ref = reference(renderer);
  ASSERT_GT(ref.covered_pixels, 1000u);
  EXPECT_EQ(ref.non_finite, 0u);
  GBuffer g = renderGBuffer(renderer);
  double worst = 0;
  for (uint32_t y = 0; y < ref.height; ++y)
    for (uint32_t x = 0; x < ref.width; ++x)
      if (g.object(x, y) >= 0) {
        glm::dvec3 d = rgb(ref.rgba, ref.width, x, y) - glm::dvec3(0.25, 0.5, 0.75);
        worst = std::max({worst, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
      }
  EXPECT_LT(worst, 1e-5);
}

// A 4x4 one-texel checker filling a 68x68 image: each texel is 17 pixels, so pixel 17k+8 is
// centred on texel k. The box integral of the bilinear reconstruction over that pixel (half-width
// h = 1/34 texel) is c0 + (c1 - c0)(h - h^2/2): the texel colour up to the blur of one pixel.
TEST_F(ReferenceTest, MagnifiedCheckerGivesTheTexelColoursAtTheirCentres) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 68, "height": 68},
    "camera": {"position": [0, 0, 1], "target": [0, 0, 0], "fov_y": 90, "near": 0.05},
    "sampler": {"wrap": "clamp_to_edge"},
    "textures": {"c": {"pattern": "checkerboard", "size": [4, 4], "cells": 4, "format": "rgba32f",
                       "color_space": "linear", "color_a": [1, 1, 1], "color_b": [0, 0, 0]}},
    "objects": [{"shape": "quad", "texture": "c"}],
    "filters": ["hw-nearest"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  ReferenceImage ref = reference(renderer);
  EXPECT_EQ(ref.covered_pixels, 68u * 68u);
  CpuTexture texture = readBackTexture(device(), renderer.objectTexture(0), scene.sampler);
  const double h = 0.5 * 4.0 / 68.0;
  for (int k = 0; k < 4; ++k)
    for (int m = 0; m < 4; ++m) {
      SCOPED_TRACE("texel " + std::to_string(k) + ", " + std::to_string(m));
      double c0 = texture.fetch({k, m, 0}, 0).r;
      glm::dvec3 got = rgb(ref.rgba, ref.width, uint32_t(17 * k + 8), uint32_t(17 * m + 8));
      EXPECT_NEAR(got.r, c0, h + 1e-4);
      EXPECT_EQ(got.r, got.g);
      if (k == 0 || k == 3 || m == 0 || m == 3) continue;  // clamped neighbours on one side
      double c1 = 1.0 - c0;
      EXPECT_NEAR(got.r, c0 + (c1 - c0) * (h - 0.5 * h * h), 2e-4);
    }
}

// The camera's exact inverse projection: window position -> ray -> the quad's plane -> (u, v).
glm::dvec3 quadCoordAt(const SceneDesc& scene, const ObjectDesc& object, double wx, double wy) {
  glm::dmat4 inverse_vp = glm::inverse(glm::dmat4(viewProjection(scene.camera, scene.width, scene.height)));
  glm::dvec2 ndc(2.0 * wx / scene.width - 1.0, 1.0 - 2.0 * wy / scene.height);
  glm::dvec4 a = inverse_vp * glm::dvec4(ndc, 0.0, 1.0), b = inverse_vp * glm::dvec4(ndc, 1.0, 1.0);
  glm::dvec3 origin = glm::dvec3(a) / a.w, dir = glm::dvec3(b) / b.w - origin;
  glm::dmat4 model(objectToWorld(object.transform));
  glm::dvec3 p0(model * glm::dvec4(0, 0, 0, 1));
  glm::dvec3 n = glm::normalize(glm::dvec3(glm::transpose(glm::inverse(glm::dmat3(model))) * glm::dvec3(0, 0, 1)));
  double t = glm::dot(p0 - origin, n) / glm::dot(dir, n);
  glm::dvec4 o = glm::inverse(model) * glm::dvec4(origin + t * dir, 1.0);
  glm::dvec3 uv((o.x + 1.0) / 2.0, (1.0 - o.y) / 2.0, 0.0);
  return uv * glm::dvec3(object.uv_scale) + glm::dvec3(object.uv_offset);
}

TEST_F(ReferenceTest, TiltedQuadMatchesTheCpuIntegralThroughTheInverseProjection) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 48, "height": 36},
    "camera": {"position": [0.2, 0.1, 2.0], "target": [0, 0, 0], "fov_y": 60, "near": 0.05},
    "textures": {"n": {"pattern": "noise", "size": [32, 32], "cells": 8, "format": "rgba32f", "color_space": "linear"}},
    "objects": [{"shape": "quad", "texture": "n", "transform": {"rotate": [-60, 25, 0]}, "uv_scale": [3, 2],
                 "uv_offset": [0.3, 0.1]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  GBuffer g = renderGBuffer(renderer);
  ReferenceImage ref = reference(renderer, 256);
  CpuTexture texture = readBackTexture(device(), renderer.objectTexture(0), scene.sampler);
  int checked = 0;
  double worst = 0;
  for (uint32_t y = 1; y + 1 < scene.height; y += 3)
    for (uint32_t x = 1; x + 1 < scene.width; x += 3) {
      if (!interiorPixel(g, x, y)) continue;
      constexpr int kGrid = 48;
      glm::dvec4 sum(0.0);
      for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i)
          sum += texture.linear(quadCoordAt(scene, scene.objects[0], x + (i + 0.5) / kGrid, y + (j + 0.5) / kGrid), 0);
      glm::dvec3 expected = glm::dvec3(sum) / double(kGrid * kGrid);
      glm::dvec3 d = rgb(ref.rgba, ref.width, x, y) - expected;
      worst = std::max({worst, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
      ++checked;
    }
  EXPECT_GT(checked, 20);
  EXPECT_LT(worst, 2e-3);  // measured 4e-4 with K >= 256
}

// The exact box integral of the bilinear reconstruction over a pixel, in fp64, for a quad whose
// u axis is the camera's x axis (a tilt about x only): then each window row maps to one texture
// row v(y) and u is affine in x along it, so the integral over x is the mean of a function that
// is linear in u between texel centres (summed exactly, piece by piece), and the integral over y
// is split where v crosses a texel centre and done by Gauss-Legendre on each smooth piece.
class ExactPixelIntegral {
 public:
  ExactPixelIntegral(const SceneDesc& scene, const CpuTexture& texture) : scene_(scene), texture_(texture) {}

  glm::dvec3 at(uint32_t px, uint32_t py) const {
    const double height = texture_.sizes[0].y;
    std::vector<double> cuts = {double(py)};  // window y where v crosses a texel centre
    double v0 = coord(px + 0.5, py).y, v1 = coord(px + 0.5, py + 1.0).y;
    double lo = std::min(v0, v1) * height - 0.5, hi = std::max(v0, v1) * height - 0.5;
    for (double k = std::floor(lo) + 1; k < hi; ++k) cuts.push_back(windowYOfV((k + 0.5) / height, px, py, v0, v1));
    cuts.push_back(py + 1.0);
    std::sort(cuts.begin(), cuts.end());
    // Three-point Gauss-Legendre on each piece, cut in four (the row mean has kinks where the
    // segment's ends cross texel centres, so the pieces are cut once more).
    const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    glm::dvec3 sum(0.0);
    for (size_t c = 0; c + 1 < cuts.size(); ++c)
      for (int part = 0; part < 4; ++part) {
        double a = cuts[c] + (cuts[c + 1] - cuts[c]) * part / 4, b = cuts[c] + (cuts[c + 1] - cuts[c]) * (part + 1) / 4;
        for (int n = 0; n < 3; ++n)
          sum += 0.5 * (b - a) * weights[n] * rowMean(px, 0.5 * (a + b) + 0.5 * (b - a) * nodes[n]);
      }
    return sum;
  }

 private:
  glm::dvec3 coord(double wx, double wy) const { return quadCoordAt(scene_, scene_.objects[0], wx, wy); }

  // v is monotonic in window y on a plane: bisect.
  double windowYOfV(double v, uint32_t px, uint32_t py, double v0, double v1) const {
    double a = py, b = py + 1.0;
    for (int i = 0; i < 60; ++i) {
      double m = 0.5 * (a + b);
      ((coord(px + 0.5, m).y < v) == (v0 < v1) ? a : b) = m;
    }
    return 0.5 * (a + b);
  }

  // The mean over x in [px, px + 1) of the texture along window row wy.
  glm::dvec3 rowMean(uint32_t px, double wy) const {
    glm::dvec3 c0 = coord(px, wy), c1 = coord(px + 1.0, wy);
    EXPECT_NEAR(c0.y, c1.y, 1e-9) << "the quad's u axis must be the camera's x axis";
    const double width = texture_.sizes[0].x, v = 0.5 * (c0.y + c1.y);
    double u0 = std::min(c0.x, c1.x), u1 = std::max(c0.x, c1.x);
    auto f = [&](double u) { return glm::dvec3(texture_.linear({u, v, 0.0}, 0)); };
    glm::dvec3 sum(0.0), prev = f(u0);
    double prev_u = u0;
    for (double k = std::floor(u0 * width - 0.5) + 1; (k + 0.5) / width < u1; ++k) {
      double u = (k + 0.5) / width;
      glm::dvec3 next = f(u);
      sum += 0.5 * (prev + next) * (u - prev_u);
      prev = next;
      prev_u = u;
    }
    sum += 0.5 * (prev + f(u1)) * (u1 - prev_u);
    return sum / (u1 - u0);
  }

  const SceneDesc& scene_;
  const CpuTexture& texture_;
};

// Unbiased (expectUnbiased) at magnification, minification and a grazing angle, against the exact
// integral over the interior pixels.
TEST_F(ReferenceTest, MatchesTheExactIntegralAtMagnificationMinificationAndGrazing) {
  struct Case {
    const char* name;
    const char* camera;
    const char* texture;
    const char* object;
  };
  const Case cases[] = {
      {"magnification", R"({"position": [0, 0, 1.2], "target": [0, 0, 0], "fov_y": 60, "near": 0.05})",
       R"({"pattern": "noise", "size": [12, 10], "cells": 4, "format": "rgba32f", "color_space": "linear"})",
       R"({"shape": "quad", "texture": "n", "uv_offset": [0.3, 0.1]})"},
      {"minification", R"({"position": [0, 0, 1.2], "target": [0, 0, 0], "fov_y": 60, "near": 0.05})",
       R"({"pattern": "noise", "size": [256, 256], "cells": 32, "format": "rgba32f", "color_space": "linear"})",
       R"({"shape": "quad", "texture": "n", "uv_scale": [9, 7], "uv_offset": [0.3, 0.1]})"},
      {"grazing", R"({"position": [0, 0.25, 2.0], "target": [0, 0, 0], "fov_y": 60, "near": 0.05})",
       R"({"pattern": "noise", "size": [64, 64], "cells": 8, "format": "rgba32f", "color_space": "linear"})",
       R"({"shape": "quad", "texture": "n", "transform": {"rotate": [-82, 0, 0], "scale": [2, 3, 1]},
           "uv_scale": [3, 12], "uv_offset": [0.3, 0.1]})"},
  };
  for (bool area_only : {false, true})
    for (const Case& c : cases) {
      SCOPED_TRACE(std::string(c.name) + (area_only ? ", area samples" : ", rows"));
      SceneDesc scene = sceneFrom(std::string(R"({"image": {"width": 40, "height": 30}, "camera": )") + c.camera +
                                  R"(, "textures": {"n": )" + c.texture + R"(}, "objects": [)" + c.object +
                                  R"(], "filters": ["hw-trilinear"]})");
      SceneRenderer renderer(device(), shaders(), scene, scene.filters);
      GBuffer g = renderGBuffer(renderer);
      ReferenceImage ref = reference(renderer, 64, area_only, !area_only);  // rows: wherever they apply
      // A table only where the plan gives pixels the rows (none magnified).
      EXPECT_EQ(ref.row_tables, area_only || std::string(c.name) == "magnification" ? 0u : 1u);
      if (!area_only && std::string(c.name) != "magnification") {
        // The rows take part of the pixels, and only pixels the host's plan gave them (its bit mask).
        std::vector<bool> taken = rowPixelMask(renderer, ref);
        EXPECT_GT(std::count(taken.begin(), taken.end(), true), 100) << "the rows must take part of the pixels";
        size_t unplanned = 0;
        for (size_t p = 0; p < taken.size(); ++p) unplanned += taken[p] && !ref.row_plan[p];
        EXPECT_EQ(unplanned, 0u);
        if (std::string(c.name) == "grazing")  // the magnified near part is not planned: the check has teeth
          EXPECT_LT(ref.row_pixels_planned, ref.covered_pixels);
        // Each pixel is drawn by one of the draw's two pipelines (the rows' within boxes around the
        // planned pixels): a pixel that neither drew would keep the clear colour, one sample.
        EXPECT_LE(ref.row_box_pixels, uint64_t(g.width) * g.height);
        EXPECT_GE(ref.row_box_pixels, ref.row_pixels_planned);
      }
      EXPECT_GE(ref.min_samples, double(ref.min_axis)) << "every covered pixel takes its samples";
      CpuTexture texture = readBackTexture(device(), renderer.objectTexture(0), scene.sampler);
      ExactPixelIntegral exact(scene, texture);
      double max_texels = 0;
      AgainstExact a = againstExact(g, ref, exact, [&](uint32_t x, uint32_t y) {
        max_texels = std::max(max_texels, double(glm::length(glm::dvec3(g.at(g.dy, x, y)))));
      });
      ASSERT_GT(a.checked, 40);
      expectUnbiased(a);
      if (std::string(c.name) == "magnification")
        EXPECT_LT(max_texels, 0.5);
      else
        EXPECT_GT(max_texels, 20.0) << "the pixels' pre-images span many texels";
    }
}

TEST_F(ReferenceTest, KAndFourKAgreeFarBetterThanTrilinear) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 96, "height": 72},
    "camera": {"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05},
    "textures": {"c": {"pattern": "checkerboard", "size": [128, 128], "cells": 8}},
    "objects": [{"shape": "plane", "texture": "c", "transform": {"scale": [10, 1, 10]}, "uv_scale": [8, 8]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  GBuffer g = renderGBuffer(renderer);
  ReferenceImage ref = reference(renderer);
  std::vector<bool> mask = coverageMask(g);
  ImageMetrics trilinear = compareImages(renderer.render(*parseFilterMode("hw-trilinear")).rgba, ref.rgba, &mask);
  EXPECT_EQ(ref.non_finite, 0u);
  EXPECT_GT(ref.max_samples, 4.0 * ref.min_axis * ref.min_axis) << "minified pixels take more samples";
  EXPECT_LT(ref.k_vs_4k.rmse, 0.1 * trilinear.rmse)
      << "K vs 4K " << ref.k_vs_4k.rmse << ", trilinear " << trilinear.rmse;
}

TEST_F(ReferenceTest, OffsetByWholePeriodsChangesNothing) {
  auto scene = [](const std::string& offset) {
    return sceneFrom(R"({
      "image": {"width": 64, "height": 48},
      "camera": {"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05},
      "sampler": {"wrap": ["repeat", "mirrored_repeat"]},
      "textures": {"c": {"pattern": "noise", "size": [64, 64], "cells": 8}},
      "objects": [{"shape": "plane", "texture": "c", "transform": {"scale": [10, 1, 10]}, "uv_scale": [8, 8],
                   "uv_offset": )" +
                     offset + R"(}],
      "filters": ["hw-trilinear", "aniso-16"]})");
  };
  SceneDesc near_origin = scene("[0.25, 0.25]"), far = scene("[100000.25, 100000.25]");
  SceneRenderer a(device(), shaders(), near_origin, near_origin.filters);
  SceneRenderer b(device(), shaders(), far, far.filters);
  EXPECT_EQ(reference(a).rgba, reference(b).rgba);
  for (const auto& mode : far.filters) EXPECT_EQ(a.render(mode).rgba, b.render(mode).rgba) << mode.name;
}

// The texel point (texels of level 0) -> window position map of a quad object, by the forward
// projection (independent of the shader's inverse homography).
glm::dvec2 windowOfTexel(const SceneDesc& scene, const ObjectDesc& object, glm::dvec2 size, glm::dvec2 t) {
  glm::dvec2 uv = (t / size - glm::dvec2(object.uv_offset)) / glm::dvec2(object.uv_scale);
  glm::dvec4 o(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y, 0.0, 1.0);
  glm::dvec4 clip = glm::dmat4(viewProjection(scene.camera, scene.width, scene.height)) *
                    glm::dmat4(objectToWorld(object.transform)) * o;
  return {(clip.x / clip.w + 1.0) / 2.0 * scene.width, (1.0 - clip.y / clip.w) / 2.0 * scene.height};
}

// The pixel's box integral in fp64 for any view of a quad: the integral over its pre-image (the
// window corners through the exact inverse projection) of f(u, v) rho(u, v), rho the window area
// per texel area (central differences of the forward projection). Gauss-Legendre in v on pieces
// cut at the corners and the texel centres, in u on pieces between texel centres.
class QuadratureThroughTheProjection {
 public:
  QuadratureThroughTheProjection(const SceneDesc& scene, const CpuTexture& texture)
      : scene_(scene), texture_(texture), size_(texture.sizes[0].x, texture.sizes[0].y) {}

  double rho(glm::dvec2 t) const {
    const double h = 1e-3;
    glm::dvec2 du = (window(t + glm::dvec2(h, 0)) - window(t - glm::dvec2(h, 0))) / (2 * h);
    glm::dvec2 dv = (window(t + glm::dvec2(0, h)) - window(t - glm::dvec2(0, h))) / (2 * h);
    return std::abs(du.x * dv.y - du.y * dv.x);
  }

  // The corners of the pixel's pre-image, in order around it (texels).
  std::array<glm::dvec2, 4> corners(uint32_t px, uint32_t py) const {
    const double wx[4] = {0, 1, 1, 0}, wy[4] = {0, 0, 1, 1};
    std::array<glm::dvec2, 4> c;
    for (int k = 0; k < 4; ++k)
      c[k] = glm::dvec2(quadCoordAt(scene_, scene_.objects[0], px + wx[k], py + wy[k])) * size_;
    return c;
  }

  // The segment of the pre-image along row v.
  static bool segment(const std::array<glm::dvec2, 4>& c, double v, double& x0, double& x1) {
    x0 = 1e300;
    x1 = -1e300;
    for (int e = 0; e < 4; ++e) {
      glm::dvec2 a = c[e], b = c[(e + 1) % 4];
      if (a.y == b.y || (v - a.y) * (v - b.y) > 0) continue;
      double x = a.x + (v - a.y) / (b.y - a.y) * (b.x - a.x);
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
    }
    return x1 > x0;
  }

  glm::dvec3 at(uint32_t px, uint32_t py) const {
    std::array<glm::dvec2, 4> c = corners(px, py);
    std::vector<double> cuts;
    double lo = 1e300, hi = -1e300;
    for (auto& p : c) {
      cuts.push_back(p.y);
      lo = std::min(lo, p.y);
      hi = std::max(hi, p.y);
    }
    for (double k = std::floor(lo - 0.5) + 1; k + 0.5 < hi; ++k) cuts.push_back(k + 0.5);
    std::sort(cuts.begin(), cuts.end());
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i + 1 < cuts.size(); ++i)
      for (int part = 0; part < 8; ++part) {
        double a = cuts[i] + (cuts[i + 1] - cuts[i]) * part / 8, b = cuts[i] + (cuts[i + 1] - cuts[i]) * (part + 1) / 8;
        for (int n = 0; n < 4; ++n) {
          double v = 0.5 * (a + b) + 0.5 * (b - a) * kNodes[n], x0, x1;
          if (segment(c, v, x0, x1)) sum += 0.5 * (b - a) * kWeights[n] * rowIntegral(v, x0, x1);
        }
      }
    return sum;
  }

 private:
  glm::dvec2 window(glm::dvec2 t) const { return windowOfTexel(scene_, scene_.objects[0], size_, t); }

  glm::dvec3 rowIntegral(double v, double x0, double x1) const {
    std::vector<double> cuts = {x0};
    for (double k = std::floor(x0 - 0.5) + 1; k + 0.5 < x1; ++k) cuts.push_back(k + 0.5);
    cuts.push_back(x1);
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      double a = cuts[i], b = cuts[i + 1];
      for (int n = 0; n < 4; ++n) {
        double u = 0.5 * (a + b) + 0.5 * (b - a) * kNodes[n];
        glm::dvec3 f(texture_.linear({u / size_.x, v / size_.y, 0.0}, 0));
        sum += 0.5 * (b - a) * kWeights[n] * rho({u, v}) * f;
      }
    }
    return sum;
  }

  static constexpr double kNodes[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                       0.8611363115940526};
  static constexpr double kWeights[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                         0.3478548451374538};
  const SceneDesc& scene_;
  const CpuTexture& texture_;
  glm::dvec2 size_;
};

// The rows under perspective with their weight varying along them (a quad turned about both
// axes, seen obliquely): the residual term keeps the estimate unbiased. Checked against the
// quadrature above; the scene must make the weight vary along the rows, and the pre-images span
// rows long enough for the row-prefix table.
TEST_F(ReferenceTest, YawedQuadMatchesAnFp64QuadratureThroughTheForwardProjection) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 40, "height": 30},
    "camera": {"position": [0, 0, 1.1], "target": [0, 0, 0], "fov_y": 70, "near": 0.05},
    "textures": {"n": {"pattern": "noise", "size": [64, 64], "cells": 8, "format": "rgba32f", "color_space": "linear"}},
    "objects": [{"shape": "quad", "texture": "n", "transform": {"rotate": [-68, 40, 0], "scale": [2, 2, 1]},
                 "uv_scale": [5, 4], "uv_offset": [0.3, 0.1]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  GBuffer g = renderGBuffer(renderer);
  ReferenceImage ref = reference(renderer, 64, false, true);  // rows wherever they apply
  CpuTexture texture = readBackTexture(device(), renderer.objectTexture(0), scene.sampler);
  QuadratureThroughTheProjection exact(scene, texture);
  double max_variation = 0, max_length = 0;
  AgainstExact a = againstExact(g, ref, exact, [&](uint32_t x, uint32_t y) {
    auto c = exact.corners(x, y);
    double mid = 0.25 * (c[0].y + c[1].y + c[2].y + c[3].y), x0, x1;
    ASSERT_TRUE(QuadratureThroughTheProjection::segment(c, mid, x0, x1));
    double r0 = exact.rho({x0, mid}), r1 = exact.rho({x1, mid});
    max_variation = std::max(max_variation, std::abs(r1 - r0) / std::max(r0, r1));
    max_length = std::max(max_length, x1 - x0);
  });
  ASSERT_GT(a.checked, 40);
  EXPECT_GT(rowPixels(renderer, ref), 300u) << "the rows must take most pixels";
  EXPECT_GT(max_variation, 0.01) << "the weight must vary along the rows";
  EXPECT_GT(max_length, double(REFERENCE_LOCAL_TEXELS + 1)) << "some rows must be long enough for the table";
  expectUnbiased(a);
}

// Slivers turned by a few degrees in their plane and seen obliquely: each pre-image's corners lie at
// four v levels, two of the zones between them thin, where the rows' endpoints slide fast along
// nearly level edges; the rows stratify each zone on its own, with its own weight (rowZones in
// reference_pixel.glsl). Checked against the quadrature above.
TEST_F(ReferenceTest, TurnedSliversMatchAnFp64Quadrature) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 40, "height": 30},
    "camera": {"position": [0, 0, 1.2], "target": [0, 0, 0], "fov_y": 60, "near": 0.05},
    "textures": {"n": {"pattern": "noise", "size": [256, 256], "cells": 32, "format": "rgba32f", "color_space": "linear"}},
    "objects": [{"shape": "quad", "texture": "n", "transform": {"rotate": [-20, 6, 3], "scale": [2, 2, 1]},
                 "uv_scale": [4, 0.75], "uv_offset": [0.3, 0.1]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  GBuffer g = renderGBuffer(renderer);
  ReferenceImage ref = reference(renderer, 64, false, true);  // rows wherever they apply
  CpuTexture texture = readBackTexture(device(), renderer.objectTexture(0), scene.sampler);
  QuadratureThroughTheProjection exact(scene, texture);
  double thinnest = 1.0;
  AgainstExact a = againstExact(g, ref, exact, [&](uint32_t x, uint32_t y) {
    auto c = exact.corners(x, y);
    double v[4] = {c[0].y, c[1].y, c[2].y, c[3].y};
    std::sort(v, v + 4);
    // The thinner corner zone (between the two lowest or the two highest corners), as a share of
    // the v extent: present, and thin.
    thinnest = std::min(thinnest, std::min(v[1] - v[0], v[3] - v[2]) / (v[3] - v[0]));
    EXPECT_GT(std::min(v[1] - v[0], v[3] - v[2]), 1e-4 * (v[3] - v[0])) << "three zones at " << x << ", " << y;
  });
  ASSERT_GT(a.checked, 40);
  EXPECT_GT(rowPixels(renderer, ref), 300u) << "the rows must take most pixels";
  EXPECT_LT(thinnest, 0.2) << "some corner zones must be thin";
  expectUnbiased(a);
}

// The table holds the fp64 running integral of each row's linear interpolation, wrapping to
// texel 0 after the last (an odd width, a float texture so that the CPU sees the same values).
TEST_F(ReferenceTest, RowPrefixTableMatchesAnFp64PrefixOfTheTexels) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 16, "height": 16},
    "camera": {"position": [0, 0, 1], "target": [0, 0, 0], "fov_y": 90, "near": 0.05},
    "textures": {"n": {"pattern": "noise", "size": [37, 19], "cells": 4, "format": "rgba32f", "color_space": "linear"}},
    "objects": [{"shape": "quad", "texture": "n"}],
    "filters": ["hw-nearest"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  RowPrefixTable table = buildRowPrefixTable(device(), shaders(), renderer.objectTexture(0));
  ASSERT_EQ(table.width, 37u);
  ASSERT_EQ(table.height, 19u);
  std::vector<double> entries = readRowPrefixEntries(device(), table);
  ASSERT_EQ(entries.size(), size_t(38) * 19 * 4);
  CpuTexture texture = readBackTexture(device(), renderer.objectTexture(0), scene.sampler);
  double worst = 0, largest = 0;
  for (int j = 0; j < 19; ++j) {
    glm::dvec4 sum(0.0);
    for (int n = 0; n <= 37; ++n) {
      const double* e = &entries[size_t(gpu::rowPrefixEntry(table.height, j, n)) * 4];
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(e[c] - sum[c]));
      largest = std::max(largest, sum.r);
      if (n < 37)
        sum += 0.5 * (glm::dvec4(texture.fetch({n, j, 0}, 0)) + glm::dvec4(texture.fetch({(n + 1) % 37, j, 0}, 0)));
    }
  }
  EXPECT_GT(largest, 5.0);
  EXPECT_LT(worst, 1e-9);
  // The column sums: S_k[n] = G_0[n] + ... + G_(k-1)[n], summed here in fp64 from the row entries.
  std::vector<double> columns = readColumnPrefixEntries(device(), table);
  ASSERT_EQ(columns.size(), size_t(38) * 20 * 4);
  double worst_column = 0, largest_column = 0;
  for (int n = 0; n <= 37; ++n) {
    glm::dvec4 sum(0.0);
    for (int k = 0; k <= 19; ++k) {
      const double* s = &columns[size_t(gpu::columnPrefixEntry(table.height, k, n)) * 4];
      for (int c = 0; c < 4; ++c) worst_column = std::max(worst_column, std::abs(s[c] - sum[c]));
      largest_column = std::max(largest_column, sum.r);
      if (k < 19)
        for (int c = 0; c < 4; ++c) sum[c] += entries[size_t(gpu::rowPrefixEntry(table.height, k, n)) * 4 + c];
    }
  }
  EXPECT_GT(largest_column, 100.0);
  EXPECT_LT(worst_column, 1e-9);
}

// Minified noise filling a 40x30 image: pre-images of about 200x160 texels, tilted, every pixel a
// row pixel.
const char* const kMinifiedNoiseScene = R"({
    "image": {"width": 40, "height": 30},
    "camera": {"position": [0, 0, 3.5], "target": [0, 0, 0], "fov_y": 20, "near": 0.05},
    "textures": {"n": {"pattern": "noise", "size": [256, 256], "cells": 8, "format": "rgba32f", "color_space": "linear"}},
    "objects": [{"shape": "quad", "texture": "n", "transform": {"rotate": [-10, 0, 0]}, "uv_scale": [36, 28]}],
    "filters": ["hw-trilinear"]})";

// Minified noise (pre-images of about 200x160 texels, tilted, 64x64 area strata at most): the
// rows' K and 4K estimates agree far better than the area samples' at the same K (the rows cost at
// most what the area samples would, by rowBudget; measured 0.10x).
TEST_F(ReferenceTest, RowsConvergeFarBetterThanAreaSamplesOnMinifiedNoise) {
  SceneDesc scene = sceneFrom(kMinifiedNoiseScene);
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  ReferenceImage rows = reference(renderer, 64, false, false, 64), area = reference(renderer, 64, true, false, 64);
  EXPECT_EQ(rows.row_tables, 1u);
  EXPECT_EQ(rows.non_finite, 0u);
  EXPECT_GT(area.k_vs_4k.rmse, 0.0);
  EXPECT_LT(rows.k_vs_4k.rmse, 0.3 * area.k_vs_4k.rmse)
      << "rows " << rows.k_vs_4k.rmse << ", area " << area.k_vs_4k.rmse;
  // Both estimate the same integral: they differ by no more than their noise.
  std::vector<bool> mask = coverageMask(renderGBuffer(renderer));
  EXPECT_LT(compareImages(rows.rgba, area.rgba, &mask).rmse, 1.5 * area.k_vs_4k.rmse + 1e-6);
}

// The rows' fixed costs weighed (the default outside these tests). A few row pixels, a small patch of
// minified noise (about 190 texels a pixel along u) in front of a magnified checker that fills the
// 96x72 image: their area samples cost less than a table's build and the rows' pipeline (3.3e7),
// so the plan gives them the area samples: no table, no rows' pipeline, and the area samples' own
// image to the last bit. At any scale the rows take them again. The minified noise alone (every
// pixel a row pixel, as cheap) keeps the rows: without them it would converge far slower.
TEST_F(ReferenceTest, AFewRowPixelsThatCannotPayTheirFixedCostsGiveWayToTheAreaSamples) {
  SceneDesc few_scene = sceneFrom(R"({
    "image": {"width": 96, "height": 72},
    "camera": {"position": [0, 0, 3.5], "target": [0, 0, 0], "fov_y": 20, "near": 0.05},
    "textures": {"n": {"pattern": "noise", "size": [256, 256], "cells": 8, "format": "rgba32f", "color_space": "linear"},
                 "c": {"pattern": "checkerboard", "size": [64, 64], "cells": 4}},
    "objects": [{"shape": "quad", "texture": "c", "transform": {"translate": [0, 0, -0.5], "scale": [2, 2, 1]}},
                {"shape": "quad", "texture": "n", "transform": {"rotate": [-10, 0, 0], "scale": [0.05, 0.04, 1]},
                 "uv_scale": [3.7, 3.0]}],
    "filters": ["hw-trilinear"]})");
  SceneDesc all_scene = sceneFrom(kMinifiedNoiseScene);
  ReferenceOptions options;
  options.min_samples = 64;
  options.max_axis = 64;
  auto render = [&](SceneRenderer& renderer, bool area_only, bool at_any_scale) {
    ReferenceOptions o = options;
    o.area_only = area_only;
    o.rows_at_any_scale = at_any_scale;
    return renderReference(renderer, renderGBuffer(renderer), o);
  };

  SceneRenderer few_renderer(device(), shaders(), few_scene, few_scene.filters);
  ReferenceImage weighed = render(few_renderer, false, false), any_scale = render(few_renderer, false, true),
                 area = render(few_renderer, true, false);
  std::cout << "a few row pixels: " << any_scale.row_pixels_planned << " of " << any_scale.covered_pixels
            << ", replacing " << any_scale.row_replaced_area_samples << " area samples (fixed costs "
            << any_scale.row_fixed_costs << ")\n";
  ASSERT_GT(any_scale.row_pixels_planned, 5u);
  EXPECT_LE(double(any_scale.row_pixels_planned), kRowsFewPixelsShare * double(any_scale.covered_pixels));
  EXPECT_EQ(any_scale.row_tables, 1u);
  EXPECT_EQ(any_scale.row_pixels_below_fixed_costs, 0u);
  EXPECT_LT(any_scale.row_replaced_area_samples, any_scale.row_fixed_costs);
  EXPECT_DOUBLE_EQ(any_scale.row_fixed_costs, rowFixedCosts(256.0 * 256.0));
  EXPECT_EQ(weighed.row_tables, 0u);
  EXPECT_EQ(weighed.row_pixels_planned, 0u);
  EXPECT_EQ(weighed.row_boxes, 0u);
  EXPECT_EQ(weighed.row_pixels_below_fixed_costs, any_scale.row_pixels_planned);
  EXPECT_EQ(weighed.total_samples, area.total_samples);
  EXPECT_EQ(weighed.rgba, area.rgba);
  EXPECT_NE(any_scale.rgba, area.rgba);

  SceneRenderer all_renderer(device(), shaders(), all_scene, all_scene.filters);
  ReferenceImage all = render(all_renderer, false, false);
  EXPECT_GT(all.row_pixels_planned, 1000u);
  EXPECT_LT(all.row_replaced_area_samples, all.row_fixed_costs);  // as cheap, but not a few pixels
  EXPECT_EQ(all.row_tables, 1u);
  EXPECT_EQ(all.row_pixels_below_fixed_costs, 0u);
}

// The rule in numbers (bench reports): grazing_checker's 540 row pixels by its horizon replace
// 3.18e7 area samples against a 2048^2 table (6.56e7 of fixed costs) and give way;
// extreme_minification's pixels, all of them rows, replace 8.05e8 against their 4096^2 table's 1.66e8.
TEST_F(ReferenceTest, RowFixedCostsGrowWithTheTableAndCountThePipelineOnce) {
  EXPECT_DOUBLE_EQ(rowFixedCosts(0.0), kRowPipelineCost);
  EXPECT_DOUBLE_EQ(rowFixedCosts(2048.0 * 2048.0) - rowFixedCosts(1024.0 * 1024.0),
                   kRowTableCostPerTexel * (2048.0 * 2048.0 - 1024.0 * 1024.0));
  EXPECT_FALSE(rowsPayTheirFixedCosts(3.18e7, 2048.0 * 2048.0));
  EXPECT_TRUE(rowsPayTheirFixedCosts(8.05e8, 4096.0 * 4096.0));
  EXPECT_TRUE(rowsPayTheirFixedCosts(rowFixedCosts(2048.0 * 2048.0), 2048.0 * 2048.0));
  EXPECT_FALSE(rowsPayTheirFixedCosts(std::nextafter(rowFixedCosts(2048.0 * 2048.0), 0.0), 2048.0 * 2048.0));
}

// Minified noise whose pre-images (about 210x210 texels) are nearly axis-aligned rectangles, turned
// like extreme_minification: the inner rectangle's exact integral (innerRect) leaves the rows only
// its slivers and corner zones. At the same number of rows (the rectangle's pixels take half as
// many, so the comparison without it takes 4 per stratum, not 8) the K and 4K estimates agree far
// better with it (measured 0.44x); the two estimate the same integral.
TEST_F(ReferenceTest, InnerRectangleTakesOutMostOfTheRowsVariance) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 48, "height": 36},
    "camera": {"position": [0, 0, 1.5], "target": [0, 0, 0], "fov_y": 60, "near": 0.05, "far": 10},
    "textures": {"n": {"pattern": "noise", "size": [512, 512], "cells": 32, "octaves": 6, "format": "rgba32f",
                       "color_space": "linear"}},
    "objects": [{"shape": "quad", "texture": "n", "transform": {"rotate": [-10, 8, 0], "scale": [1.8, 1.4, 1]},
                 "uv_scale": [20, 15.6]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  GBuffer g = renderGBuffer(renderer);
  ReferenceOptions options;
  options.min_samples = 64;
  options.max_axis = 64;
  options.rows_always = true;  // the rows at their own count in both (no budget, no choice)
  ReferenceImage with = renderReference(renderer, g, options);
  options.no_rectangle = true;
  options.rows_per_stratum = 4;
  ReferenceImage without = renderReference(renderer, g, options);
  EXPECT_EQ(with.row_pixels_planned, with.covered_pixels);
  EXPECT_EQ(with.non_finite, 0u);
  // The same rows per pixel, but for the few whose rectangle holds less than 80% of the pre-image.
  EXPECT_GE(with.mean_samples, without.mean_samples);
  EXPECT_LT(with.mean_samples, 1.1 * without.mean_samples);
  EXPECT_GT(without.k_vs_4k.rmse, 0.0);
  EXPECT_LT(with.k_vs_4k.rmse, 0.6 * without.k_vs_4k.rmse)
      << "with " << with.k_vs_4k.rmse << ", without " << without.k_vs_4k.rmse;
  std::vector<bool> mask = coverageMask(g);
  EXPECT_LT(compareImages(with.rgba, without.rgba, &mask).rmse, 1.5 * without.k_vs_4k.rmse + 1e-7);
}

// A grid seen at a grazing angle with a yaw (near_plane_grazing, small): close to the horizon the
// pre-images are long thin slivers along v, crossed by the grid's lines. There the area samples'
// many strata across the sliver share each line along the rows, and the rows (cost-matched, N
// strata along v) converge slower; the pixels take the estimator that converges faster, so the
// rows never make the reference converge slower than the area samples alone (before the choice:
// measured 2.3x at 512x384).
TEST_F(ReferenceTest, RowsConvergeNoSlowerThanAreaSamplesOnAGrazingGrid) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 96, "height": 72},
    "camera": {"position": [0.3, 0.02, 0], "target": [0, -0.05, -1], "fov_y": 70, "near": 0.1, "far": 500},
    "textures": {"g": {"pattern": "grid", "size": [256, 256], "cells": 8, "line_width": 0.1,
                       "color_a": [1, 1, 1], "color_b": [0.05, 0.2, 0.05]}},
    "objects": [{"shape": "quad", "texture": "g", "transform": {"rotate": [-90, 0, 0], "scale": [50, 50, 1]},
                 "uv_scale": [100, 100]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  ReferenceImage rows = reference(renderer, 256, false), area = reference(renderer, 256, true);
  EXPECT_EQ(rows.non_finite, 0u);
  EXPECT_GT(area.k_vs_4k.rmse, 0.0);
  EXPECT_LE(rows.k_vs_4k.rmse, 1.05 * area.k_vs_4k.rmse)
      << "rows " << rows.k_vs_4k.rmse << ", area " << area.k_vs_4k.rmse;
}

// Small slivers along u (6 x 0.8 texels, a checker with 32-texel cells, slightly tilted): the area
// samples' 1024 strata are narrower than a texel along u and resolve the bilinear ramps of the
// checker's edges, while the rows' 64 strata along v see those edges as the rows' endpoints slide
// across them. rowsConvergeFaster gives these pixels the area samples (its rule on the strata's
// width), and the rows' zones (rowZones) keep the rows' own estimate there within this bound too;
// without both (9bbd3a3) the K vs 4K difference was 1.7x the area samples' (0.00024 against 0.00014).
TEST_F(ReferenceTest, RowsConvergeNoSlowerThanAreaSamplesOnSmallSlivers) {
  SceneDesc scene = sceneFrom(R"({
    "image": {"width": 64, "height": 48},
    "camera": {"position": [0, 0, 1.5], "target": [0, 0, 0], "fov_y": 60, "near": 0.05, "far": 10},
    "textures": {"c": {"pattern": "checkerboard", "size": [512, 512], "cells": 16,
                       "color_a": [0.95, 0.95, 0.95], "color_b": [0.6, 0.05, 0.05]}},
    "objects": [{"shape": "quad", "texture": "c", "transform": {"rotate": [-10, 8, 0], "scale": [1.8, 1.4, 1]},
                 "uv_scale": [0.75, 0.078]}],
    "filters": ["hw-trilinear"]})");
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  ReferenceImage rows = reference(renderer, 1024, false), area = reference(renderer, 1024, true);
  EXPECT_EQ(rows.non_finite, 0u);
  EXPECT_GT(area.k_vs_4k.rmse, 0.0);
  EXPECT_LE(rows.k_vs_4k.rmse, 1.05 * area.k_vs_4k.rmse)
      << "rows " << rows.k_vs_4k.rmse << ", area " << area.k_vs_4k.rmse;
}

}  // namespace
}  // namespace tf::test
