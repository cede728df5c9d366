// The device's pipeline cache (vk/pipeline_cache): one pipeline per key, shared by every user of
// the device; after a (simulated) hot reload of one shader only the pipelines built from it are
// created again, lazily, and the rest are reused. Creations are counted by the cache.
#include <gtest/gtest.h>

#include "render/mesh.h"
#include "render/scene_renderer.h"
#include "scene/filter_registry.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vk/pipeline_cache.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

class PipelineCacheTest : public VulkanTest {
 protected:
  static GraphicsPipelineDesc sceneDesc(const std::string& fragment) {
    GraphicsPipelineDesc desc;
    desc.vertex_name = "scene.vert";
    desc.fragment_name = fragment;
    desc.vertex_input.stride = sizeof(Vertex);
    desc.vertex_input.attributes = {{VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                                    {VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                                    {VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)}};
    return desc;
  }
};

TEST_F(PipelineCacheTest, AReloadRebuildsOnlyThePipelinesOfTheChangedShader) {
  ShaderLibrary shaders(defaultShaderDir());  // its own: recompile() below leaves the suite's alone
  PipelineCache& cache = device().pipelines();
  const uint64_t start = cache.creations();
  auto lookUpAll = [&] {
    return std::vector<const Pipeline*>{&cache.compute(shaders, "texture/procedural.comp"),
                                        &cache.compute(shaders, "texture/mip_downsample.comp", {{0, 1}}),
                                        &cache.compute(shaders, "texture/mip_downsample.comp", {{0, 2}}),
                                        &cache.graphics(shaders, sceneDesc("filters/bilinear.frag")),
                                        &cache.graphics(shaders, sceneDesc("filters/nearest.frag"))};
  };
  const auto first = lookUpAll();
  EXPECT_EQ(cache.creations() - start, 5u);
  EXPECT_EQ(lookUpAll(), first);  // the same entries, nothing created
  EXPECT_EQ(cache.creations() - start, 5u);

  // The mip shader: its two variants are created again, the others are reused.
  ASSERT_TRUE(shaders.recompile({"texture/mip_downsample.comp"}).ok);
  EXPECT_EQ(cache.creations() - start, 5u);  // lazily: nothing before the next lookup
  lookUpAll();
  EXPECT_EQ(cache.creations() - start, 7u);
  lookUpAll();
  EXPECT_EQ(cache.creations() - start, 7u);

  // The vertex shader: both graphics pipelines, no compute one.
  ASSERT_TRUE(shaders.recompile({"scene.vert"}).ok);
  lookUpAll();
  EXPECT_EQ(cache.creations() - start, 9u);

  // Dropped (the other reload path) rather than recompiled: compiled again on the next lookup.
  const auto dropped = shaders.invalidate(defaultShaderDir() / "texture/procedural.comp");
  ASSERT_EQ(dropped, std::vector<std::string>{"texture/procedural.comp"});
  lookUpAll();
  EXPECT_EQ(cache.creations() - start, 10u);

  // Another library (another shader folder's SPIR-V) never shares this one's pipelines.
  ShaderLibrary other(defaultShaderDir());
  cache.compute(other, "texture/procedural.comp");
  EXPECT_EQ(cache.creations() - start, 11u);
}

TEST_F(PipelineCacheTest, RenderersShareThePipelinesOfTheirTexturesAndModes) {
  TempDir dir;
  const SceneDesc scene = loadSceneFile(dir.write("scene.json", R"({
    "image": {"width": 32, "height": 32},
    "camera": {"position": [0, 1, 2], "target": [0, 0, 0]},
    "textures": {"checker": {"type": "procedural", "pattern": "checkerboard", "size": [64, 64], "cells": 8}},
    "objects": [{"shape": "plane", "texture": "checker"}],
    "filters": ["bilinear", "trilinear"]
  })"));
  ShaderLibrary shaders(defaultShaderDir());
  const std::vector<FilterMode> modes = {*parseFilterMode("bilinear"), *parseFilterMode("trilinear")};
  PipelineCache& cache = device().pipelines();
  auto build = [&] {
    SceneRenderer renderer(device(), shaders, scene, modes);
    for (const auto& mode : modes) renderer.prepare(mode);
  };
  const uint64_t start = cache.creations();
  build();
  const uint64_t one_renderer = cache.creations() - start;
  EXPECT_GE(one_renderer, 4u);  // procedural, at least one mip pass, two modes' draws
  build();
  EXPECT_EQ(cache.creations() - start, one_renderer);  // a second renderer creates nothing

  // An edit to the texture-building shader rebuilds its pipeline and nothing else.
  ASSERT_TRUE(shaders.recompile({"texture/procedural.comp"}).ok);
  build();
  EXPECT_EQ(cache.creations() - start, one_renderer + 1);
  // An edit to one mode's fragment shader: that mode's draw pipeline only.
  ASSERT_TRUE(shaders.recompile({"filters/trilinear.frag"}).ok);
  build();
  EXPECT_EQ(cache.creations() - start, one_renderer + 2);
}

}  // namespace
}  // namespace tf::test
