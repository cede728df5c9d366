// End-to-end rendering tests on the device: texel colours under magnification, perspective vs
// affine interpolation against an analytic reference, and 1D and 3D (solid) textures.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/camera.h"
#include "render/mesh.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

class RenderTest : public VulkanTest {
 protected:
  SceneDesc load(const std::string& json) { return loadSceneFile(dir_.write("scene.json", json)); }

  RenderedImage render(const SceneDesc& scene, const std::string& mode_name) {
    FilterMode mode = *parseFilterMode(mode_name);
    SceneRenderer renderer(device(), shaders(), scene, {mode});
    return renderer.render(mode);
  }

  void writeImage(const std::string& name, int w, int h, OIIO::TypeDesc type, const void* data) {
    auto out = OIIO::ImageOutput::create((dir_ / name).string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open((dir_ / name).string(), OIIO::ImageSpec(w, h, 4, type)));
    ASSERT_TRUE(out->write_image(type, data));
    ASSERT_TRUE(out->close());
  }

  TempDir dir_;
};

// A 2x2-unit quad at z=0 seen from (0,0,1) with a 90 degree field of view fills the image exactly.
std::string fullScreenQuadScene(const std::string& texture_json, const std::string& filter,
                                const std::string& extra = "") {
  return R"({
    "image": {"width": 256, "height": 256},
    "camera": {"position": [0, 0, 1], "target": [0, 0, 0], "fov_y": 90, "near": 0.1, "far": 10},
    "textures": {"t": )" +
         texture_json + R"(},
    "objects": [{"shape": "quad", "texture": "t"}],)" +
         extra + R"(
    "filters": [")" +
         filter + R"("]
  })";
}

glm::vec4 texelColor(int i, int j) { return {60 * i / 255.0f, 60 * j / 255.0f, ((i + j) % 2) * 200 / 255.0f, 1.0f}; }

TEST_F(RenderTest, MagnifiedTexelsKeepTheirColours) {
  uint8_t texels[4 * 4 * 4];
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      glm::vec4 c = texelColor(i, j) * 255.0f;
      uint8_t* t = &texels[(j * 4 + i) * 4];
      for (int k = 0; k < 4; ++k) t[k] = uint8_t(std::lround(c[k]));
    }
  writeImage("texels.png", 4, 4, OIIO::TypeDesc::UINT8, texels);
  const std::string texture = R"({"type": "file", "path": "texels.png", "color_space": "linear"})";
  for (const char* mode : {"hw-nearest", "hw-bilinear"}) {
    SCOPED_TRACE(mode);
    RenderedImage image = render(load(fullScreenQuadScene(texture, mode)), mode);
    // Each texel covers 64x64 pixels; row 0 of the texture is the top of the quad. Pixel
    // (32+64i, 32+64j) lies 1/128 of a texel off texel (i,j)'s centre in x and y, so bilinear
    // blends in its neighbours with weight 1/128 each way (repeat wrap); the sampler's weights
    // carry 8 sub-texel bits (subTexelPrecisionBits), hence the 2/256 tolerance.
    bool nearest = std::string(mode) == "hw-nearest";
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        glm::vec4 got = image.pixel(32 + 64 * i, 32 + 64 * j);
        glm::vec4 want = texelColor(i, j);
        if (!nearest) {
          const float w = 1.0f / 128;
          want = (1 - w) * (1 - w) * texelColor(i, j) + w * (1 - w) * texelColor((i + 1) % 4, j) +
                 (1 - w) * w * texelColor(i, (j + 1) % 4) + w * w * texelColor((i + 1) % 4, (j + 1) % 4);
        }
        for (int k = 0; k < 4; ++k)
          EXPECT_NEAR(got[k], want[k], nearest ? 1e-6f : 2.0f / 256) << "texel " << i << "," << j;
      }
  }
}

TEST_F(RenderTest, SrgbTexturesAreDecodedToLinear) {
  RenderedImage image = render(load(fullScreenQuadScene(
                                   R"({"type": "procedural", "pattern": "checkerboard", "size": [2, 2], "cells": 1,
                                       "color_a": [0.2, 0.5, 0.8], "color_space": "srgb"})",
                                   "hw-nearest")),
                               "hw-nearest");
  // The texel is stored sRGB-encoded in 8 bits and decoded by the sampler: linear within 1/255.
  glm::vec4 got = image.pixel(128, 128);
  EXPECT_NEAR(got.r, 0.2f, 0.2f / 100 + 1.0f / 255);
  EXPECT_NEAR(got.g, 0.5f, 0.5f / 100 + 1.0f / 255);
  EXPECT_NEAR(got.b, 0.8f, 0.8f / 100 + 1.0f / 255);
}

// A quad tilted away from the camera, textured with its own (u,v): the perspective-correct
// image matches the analytic ray-plane (u,v) everywhere; the affine one only near the vertices.
class InterpolationTest : public RenderTest {
 protected:
  static constexpr int kSize = 256;
  static constexpr int kTexels = 64;

  void SetUp() override {
    RenderTest::SetUp();
    std::vector<float> texels(kTexels * kTexels * 4);
    for (int y = 0; y < kTexels; ++y)
      for (int x = 0; x < kTexels; ++x) {
        float* t = &texels[(y * kTexels + x) * 4];
        t[0] = (x + 0.5f) / kTexels;
        t[1] = (y + 0.5f) / kTexels;
        t[2] = 0;
        t[3] = 1;
      }
    writeImage("uv.exr", kTexels, kTexels, OIIO::TypeDesc::FLOAT, texels.data());
  }

  std::string scene(const std::string& interpolation) {
    return R"({
      "image": {"width": 256, "height": 256},
      "camera": {"position": [0, 0, 3.2], "target": [0, 0, 0], "fov_y": 60, "near": 0.1, "far": 10},
      "interpolation": ")" +
           interpolation + R"(",
      "sampler": {"wrap": "clamp_to_edge"},
      "textures": {"uv": {"type": "file", "path": "uv.exr", "color_space": "linear"}},
      "objects": [{"shape": "quad", "texture": "uv", "transform": {"rotate": [-60, 0, 0]}}],
      "filters": ["hw-bilinear"]
    })";
  }

  // The quad's object-space point seen through pixel (px,py), from the ray-plane intersection.
  static std::optional<glm::vec2> analyticUv(const SceneDesc& scene, int px, int py) {
    glm::mat4 inv_vp = glm::inverse(viewProjection(scene.camera, scene.width, scene.height));
    float nx = (px + 0.5f) / scene.width * 2 - 1;
    float ny = 1 - (py + 0.5f) / scene.height * 2;  // row 0 is the top (+y)
    glm::vec4 a = inv_vp * glm::vec4(nx, ny, 0, 1);
    glm::vec4 b = inv_vp * glm::vec4(nx, ny, 1, 1);
    glm::dvec3 origin = glm::dvec3(a) / double(a.w);
    glm::dvec3 dir = glm::dvec3(b) / double(b.w) - origin;
    glm::dmat4 to_object = glm::inverse(glm::dmat4(objectToWorld(scene.objects[0].transform)));
    glm::dvec3 o = glm::dvec3(to_object * glm::dvec4(origin, 1));
    glm::dvec3 d = glm::dvec3(to_object * glm::dvec4(dir, 0));
    if (std::abs(d.z) < 1e-12) return {};
    double t = -o.z / d.z;
    glm::dvec3 q = o + t * d;
    if (std::abs(q.x) > 0.9 || std::abs(q.y) > 0.9) return {};
    return glm::vec2((q.x + 1) / 2, (1 - q.y) / 2);
  }

  // Pixel of an object-space point of the quad.
  static glm::ivec2 pixelOf(const SceneDesc& scene, glm::vec3 q) {
    glm::vec4 clip = viewProjection(scene.camera, scene.width, scene.height) *
                     objectToWorld(scene.objects[0].transform) * glm::vec4(q, 1);
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int((ndc.x + 1) / 2 * scene.width), int((1 - ndc.y) / 2 * scene.height)};
  }
};

TEST_F(InterpolationTest, PerspectiveMatchesAnalyticUvAndAffineDoesNot) {
  SceneDesc perspective = load(scene("perspective"));
  SceneDesc affine = load(scene("affine"));
  RenderedImage p = render(perspective, "hw-bilinear");
  RenderedImage a = render(affine, "hw-bilinear");
  double max_perspective_error = 0, max_affine_error = 0;
  int checked = 0;
  for (int y = 0; y < kSize; y += 2)
    for (int x = 0; x < kSize; x += 2) {
      auto uv = analyticUv(perspective, x, y);
      if (!uv) continue;
      ++checked;
      glm::vec4 pp = p.pixel(x, y), ap = a.pixel(x, y);
      max_perspective_error =
          std::max({max_perspective_error, double(std::abs(pp.r - uv->x)), double(std::abs(pp.g - uv->y))});
      max_affine_error = std::max({max_affine_error, double(std::abs(ap.r - uv->x)), double(std::abs(ap.g - uv->y))});
    }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(max_perspective_error, 2e-3) << "perspective-correct (u,v) differs from the ray-plane intersection";
  EXPECT_GT(max_affine_error, 0.03) << "affine interpolation should visibly differ inside the triangles";
}

TEST_F(InterpolationTest, PerspectiveAndAffineAgreeAtTheVertices) {
  SceneDesc perspective = load(scene("perspective"));
  SceneDesc affine = load(scene("affine"));
  RenderedImage p = render(perspective, "hw-bilinear");
  RenderedImage a = render(affine, "hw-bilinear");
  // The affine error peaks inside the triangles ...
  float peak = 0;
  for (uint32_t y = 0; y < p.height; ++y)
    for (uint32_t x = 0; x < p.width; ++x)
      if (p.pixel(x, y).a > 0 && analyticUv(perspective, x, y))
        peak =
            std::max({peak, std::abs(a.pixel(x, y).r - p.pixel(x, y).r), std::abs(a.pixel(x, y).g - p.pixel(x, y).g)});
  EXPECT_GT(peak, 0.03f);
  // ... and vanishes towards the vertices, where both interpolate the same (u,v): 1.5% of the
  // quad's side from each corner it is a small fraction of the peak.
  const float c = 0.985f;
  for (glm::vec3 corner : {glm::vec3(-c, c, 0), glm::vec3(c, c, 0), glm::vec3(-c, -c, 0), glm::vec3(c, -c, 0)}) {
    glm::ivec2 px = pixelOf(perspective, corner);
    glm::vec4 pp = p.pixel(px.x, px.y), ap = a.pixel(px.x, px.y);
    SCOPED_TRACE(testing::Message() << "corner pixel " << px.x << "," << px.y);
    EXPECT_NEAR(pp.r, (corner.x + 1) / 2, 0.02);
    EXPECT_NEAR(pp.g, (1 - corner.y) / 2, 0.02);
    EXPECT_LT(std::abs(ap.r - pp.r), 0.25f * peak);
    EXPECT_LT(std::abs(ap.g - pp.g), 0.25f * peak);
  }
}

TEST_F(RenderTest, AffineGroundPlaneCrossingTheNearPlaneStaysFinite) {
  // The plane's near corners lie behind the camera, so its triangles are clipped at the near
  // plane; lavapipe's `noperspective` attributes come out NaN there, ours must not.
  SceneDesc scene = load(R"({
    "image": {"width": 96, "height": 72},
    "camera": {"position": [0, 0.5, 4], "target": [0, 0, -4], "near": 0.05},
    "interpolation": "affine",
    "textures": {"c": {"pattern": "checkerboard", "size": [64, 64]}},
    "objects": [{"shape": "plane", "texture": "c", "transform": {"scale": [20, 1, 20]}, "uv_scale": [20, 20]}],
    "filters": ["hw-trilinear"]
  })");
  for (const char* mode : {"hw-trilinear", "trilinear", "ewa"}) {
    RenderedImage image = render(scene, mode);
    size_t bad = 0;
    for (float v : image.rgba) bad += !std::isfinite(v);
    EXPECT_EQ(bad, 0u) << mode;
  }
}

TEST_F(RenderTest, OneDimensionalRampIsIndexedByU) {
  RenderedImage image = render(load(fullScreenQuadScene(
                                   R"({"type": "procedural", "pattern": "ramp", "size": [256], "color_space": "linear",
                                       "format": "rgba32f",
                                       "stops": [{"position": 0, "color": [0, 0, 0]}, {"position": 1, "color": [1, 0.5, 0]}]})",
                                   "hw-bilinear", R"("sampler": {"wrap": "clamp_to_edge"},)")),
                               "hw-bilinear");
  for (int x = 8; x < 256; x += 16) {
    float u = (x + 0.5f) / 256;
    glm::vec4 top = image.pixel(x, 10), bottom = image.pixel(x, 245);
    EXPECT_NEAR(top.r, u, 0.01) << "x=" << x;
    EXPECT_NEAR(top.g, 0.5f * u, 0.01) << "x=" << x;
    EXPECT_FLOAT_EQ(top.r, bottom.r) << "a 1D texture must not vary with v";
  }
}

TEST_F(RenderTest, SolidTextureUsesObjectSpacePosition) {
  // A 2x2x2-cell 3D checker mapped onto the cube through its object-space position: on the
  // front face (z = +1) the cells alternate with x and y.
  SceneDesc scene = load(R"({
    "image": {"width": 128, "height": 128},
    "camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fov_y": 30, "near": 0.1, "far": 20},
    "textures": {"solid": {"type": "procedural", "pattern": "checkerboard", "size": [8, 8, 8], "cells": 2,
                           "color_a": [1, 0, 0], "color_b": [0, 1, 0], "color_space": "linear"}},
    "objects": [{"shape": "cube", "texture": "solid", "uv_scale": [0.49, 0.49, 0.49], "uv_offset": [0.5, 0.5, 0.5]}],
    "filters": ["hw-nearest"]
  })");
  RenderedImage image = render(scene, "hw-nearest");
  glm::mat4 vp = viewProjection(scene.camera, scene.width, scene.height);
  auto at = [&](float x, float y) {
    glm::vec4 clip = vp * glm::vec4(x, y, 1, 1);
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return image.pixel(int((ndc.x + 1) / 2 * 128), int((1 - ndc.y) / 2 * 128));
  };
  // cell = (x>0, y>0, z>0 -> 1); colour a where the cell parity is even.
  EXPECT_EQ(at(-0.5f, 0.5f), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(at(0.5f, 0.5f), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(at(-0.5f, -0.5f), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(at(0.5f, -0.5f), glm::vec4(1, 0, 0, 1));
}

TEST_F(RenderTest, NoiseVolumeOnSphereIsNonTrivialAndBounded) {
  SceneDesc scene = load(R"({
    "image": {"width": 128, "height": 128},
    "camera": {"position": [0, 0, 3], "target": [0, 0, 0], "fov_y": 50},
    "background": [0, 0, 1],
    "textures": {"marble": {"type": "procedural", "pattern": "noise", "size": [32, 32, 32], "cells": 4,
                            "color_a": [1, 1, 1], "color_b": [0, 0, 0], "color_space": "linear"}},
    "objects": [{"shape": "sphere", "texture": "marble", "uv_scale": [0.5, 0.5, 0.5], "uv_offset": [0.5, 0.5, 0.5]}],
    "filters": ["hw-trilinear"]
  })");
  RenderedImage image = render(scene, "hw-trilinear");
  double sum = 0, sum2 = 0;
  int n = 0;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      glm::vec4 c = image.pixel(x, y);
      if (c.b == 1 && c.r == 0) continue;  // background
      EXPECT_NEAR(c.r, c.g, 1e-6);
      EXPECT_GE(c.r, 0.0f);
      EXPECT_LE(c.r, 1.0f);
      sum += c.r;
      sum2 += c.r * c.r;
      ++n;
    }
  ASSERT_GT(n, 128 * 128 / 3) << "the sphere should cover a good part of the image";
  double mean = sum / n, variance = sum2 / n - mean * mean;
  EXPECT_GT(std::sqrt(variance), 0.03) << "the noise volume should vary across the sphere";
  EXPECT_GT(mean, 0.2);
  EXPECT_LT(mean, 0.8);
}

TEST_F(RenderTest, LambertScalesTheTextureByTheLight) {
  const std::string texture = R"({"type": "procedural", "pattern": "checkerboard", "size": [2, 2], "cells": 1,
                                  "color_a": [0.5, 0.5, 0.5], "color_space": "linear", "format": "rgba32f"})";
  // Light straight along -z onto the quad facing +z: diffuse 1, plus ambient 0.25.
  SceneDesc scene = load(fullScreenQuadScene(
      texture, "hw-nearest",
      R"("shading": {"model": "lambert", "light_direction": [0, 0, -1], "light_color": [1, 1, 1], "ambient": 0.25},)"));
  EXPECT_NEAR(render(scene, "hw-nearest").pixel(100, 100).r, 0.5f * 1.25f, 1e-5);
  // Light grazing at 60 degrees from the normal: diffuse cos 60 = 0.5.
  scene.shading.light_direction = {0, -std::sin(glm::radians(60.0f)), -0.5f};
  EXPECT_NEAR(render(scene, "hw-nearest").pixel(100, 100).r, 0.5f * 0.75f, 1e-4);
}

}  // namespace
}  // namespace tf::test
