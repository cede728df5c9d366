// The reaction_diffusion pattern: the device simulation against its CPU twin for a few steps,
// the initial state, and the scene fields that configure it.
#include <gtest/gtest.h>

#include <cstring>

#include "core/errors.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "texture/gpu_texture.h"
#include "texture/procedural_reference.h"
#include "texture/reaction_diffusion.h"
#include "texture/texel_format.h"
#include "vk/image_readback.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

TextureDesc simulation(uint32_t w, uint32_t h, int steps) {
  TextureDesc d;
  d.name = "rd";
  d.dimension = 2;
  d.size = {w, h, 1};
  d.format = TexelFormat::Rgba32F;
  d.color_space = ColorSpace::Linear;
  d.procedural.pattern = ProceduralPattern::ReactionDiffusion;
  d.procedural.seed = 5;
  d.procedural.color_a = {1.0f, 0.8f, 0.6f, 1.0f};
  d.procedural.color_b = {0.0f, 0.1f, 0.3f, 1.0f};
  d.procedural.reaction_diffusion.steps = steps;
  d.procedural.reaction_diffusion.spots = 6;
  d.procedural.reaction_diffusion.spot_radius = 0.08f;
  return d;
}

class ReactionDiffusionTest : public VulkanTest {
 protected:
  std::vector<glm::vec4> gpuTexels(const TextureDesc& desc) {
    GpuTexture texture = buildTexture(device(), shaders(), desc, {}, "textures.rd", nullptr);
    auto bytes = readImageLevel(device(), texture.image, 0, bytesPerTexel(desc.format));
    std::vector<glm::vec4> texels(bytes.size() / sizeof(glm::vec4));
    std::memcpy(texels.data(), bytes.data(), bytes.size());
    return texels;
  }
  static double maxDifference(const std::vector<glm::vec4>& gpu, const std::vector<glm::dvec4>& cpu) {
    EXPECT_EQ(gpu.size(), cpu.size());
    double worst = 0;
    for (size_t i = 0; i < std::min(gpu.size(), cpu.size()); ++i)
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(gpu[i][c]) - cpu[i][c]));
    return worst;
  }
};

TEST_F(ReactionDiffusionTest, DeviceStepsMatchTheCpuTwin) {
  // Not square, so a swapped x/y shows; the spots cross the edges, so the torus wrap is checked.
  for (int steps : {0, 1, 2, 25}) {
    SCOPED_TRACE(steps);
    TextureDesc desc = simulation(48, 40, steps);
    EXPECT_LT(maxDifference(gpuTexels(desc), reactionDiffusionReference(desc)), 1e-5);
  }
}

TEST_F(ReactionDiffusionTest, EightBitTexelsRoundLikeOtherPatterns) {
  TextureDesc desc = simulation(32, 32, 10);
  desc.format = TexelFormat::Rgba8;
  GpuTexture texture = buildTexture(device(), shaders(), desc, {}, "textures.rd", nullptr);
  auto bytes = readImageLevel(device(), texture.image, 0, 4);
  auto reference = proceduralReference(desc);
  double worst = 0;
  for (size_t i = 0; i < reference.size(); ++i)
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(bytes[i * 4 + c] - reference[i][c] * 255.0));
  EXPECT_LE(worst, 0.5 + 1e-3);
}

TEST(ReactionDiffusionTwin, InitialStateHasSeededSpotsThatWrap) {
  TextureDesc desc = simulation(64, 64, 0);
  auto state = reactionDiffusionInitialState(desc);
  size_t spot = 0;
  for (const auto& s : state) {
    ASSERT_TRUE((s == glm::vec2(1, 0)) || (s == glm::vec2(0.5f, 0.25f)));
    spot += s.y > 0;
  }
  // 6 discs of radius 5.12 texels: about 6 * pi * 5.12^2 = 494 texels (fewer where they overlap).
  EXPECT_GT(spot, 200u);
  EXPECT_LT(spot, 600u);
  TextureDesc other = desc;
  other.procedural.seed = 6;
  EXPECT_NE(reactionDiffusionInitialState(other), state) << "the seed places the spots";
}

TEST(ReactionDiffusionTwin, TheSystemEvolvesAndStaysInTheUnitSquare) {
  TextureDesc desc = simulation(32, 32, 0);
  desc.procedural.reaction_diffusion.spot_radius = 0.15f;  // smaller spots die out
  auto state = reactionDiffusionInitialState(desc);
  std::vector<glm::vec2> next;
  for (int i = 0; i < 200; ++i) {
    reactionDiffusionStep(state, next, 32, 32, desc.procedural.reaction_diffusion);
    std::swap(state, next);
  }
  double spread = 0;
  for (const auto& s : state) {
    ASSERT_GE(s.x, 0.0f);
    ASSERT_LE(s.x, 1.0f);
    ASSERT_GE(s.y, 0.0f);
    ASSERT_LE(s.y, 1.0f);
    spread = std::max(spread, double(s.y));
  }
  EXPECT_GT(spread, 0.1) << "v survives 200 steps with the default feed and kill rates";
}

std::string rdScene(const std::string& texture_extra) {
  return R"({"textures": {"rd": {"pattern": "reaction_diffusion", "size": [64, 64])" + texture_extra +
         R"(}}, "objects": [{"shape": "quad", "texture": "rd"}], "filters": ["hw-trilinear"]})";
}

TEST(ReactionDiffusionScene, FieldsAreParsed) {
  TempDir dir;
  SceneDesc scene = loadSceneFile(dir.write("rd.json", rdScene(R"(, "seed": 9, "reaction_diffusion": {
      "steps": 300, "feed": 0.03, "kill": 0.06, "diffusion": [0.9, 0.4], "time_step": 0.5, "spots": 3,
      "spot_radius": 0.1})")));
  const TextureDesc& t = scene.textures.at("rd");
  EXPECT_EQ(t.procedural.pattern, ProceduralPattern::ReactionDiffusion);
  const ReactionDiffusionDesc& rd = t.procedural.reaction_diffusion;
  EXPECT_EQ(rd.steps, 300);
  EXPECT_FLOAT_EQ(rd.feed, 0.03f);
  EXPECT_FLOAT_EQ(rd.kill, 0.06f);
  EXPECT_FLOAT_EQ(rd.diffusion_u, 0.9f);
  EXPECT_FLOAT_EQ(rd.diffusion_v, 0.4f);
  EXPECT_FLOAT_EQ(rd.time_step, 0.5f);
  EXPECT_EQ(rd.spots, 3);
  EXPECT_FLOAT_EQ(rd.spot_radius, 0.1f);
  EXPECT_EQ(t.procedural.seed, 9u);
}

TEST(ReactionDiffusionScene, BadSettingsNameTheField) {
  struct Case {
    std::string extra, field;
  };
  for (const Case& c : std::vector<Case>{
           {R"(, "reaction_diffusion": {"steps": -1})", "textures.rd.reaction_diffusion.steps"},
           {R"(, "reaction_diffusion": {"stpes": 10})", "textures.rd.reaction_diffusion.stpes"},
           {R"(, "reaction_diffusion": {"diffusion": [1.5, 0.5]})", "textures.rd.reaction_diffusion.diffusion[0]"},
           {R"(, "reaction_diffusion": {"time_step": 2})", "textures.rd.reaction_diffusion.time_step"},
       }) {
    TempDir dir;
    try {
      loadSceneFile(dir.write("rd.json", rdScene(c.extra)));
      ADD_FAILURE() << "accepted: " << c.extra;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
  }
  TempDir dir;
  EXPECT_THROW(loadSceneFile(dir.write("big.json", R"({"textures": {"rd": {"pattern": "reaction_diffusion",
      "size": [8192, 8]}}, "objects": [{"shape": "quad", "texture": "rd"}], "filters": ["hw-nearest"]})")),
               InputError);
  try {  // 4096 x 4096 x 300 steps is beyond 2^32 texel updates
    loadSceneFile(dir.write("work.json", R"({"textures": {"rd": {"pattern": "reaction_diffusion",
        "size": [4096, 4096], "reaction_diffusion": {"steps": 300}}}, "objects": [{"shape": "quad", "texture": "rd"}],
        "filters": ["hw-nearest"]})"));
    ADD_FAILURE() << "a simulation of 5e9 texel updates was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("steps * texels"), std::string::npos) << e.what();
  }
  try {
    loadSceneFile(dir.write("3d.json", R"({"textures": {"rd": {"pattern": "reaction_diffusion", "size": [8, 8, 8]}},
        "objects": [{"shape": "cube", "texture": "rd"}], "filters": ["hw-nearest"]})"));
    ADD_FAILURE() << "a 3D reaction_diffusion texture was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("textures.rd.pattern: the reaction_diffusion pattern needs a 2D texture"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadSceneFile(dir.write("other.json", R"({"textures": {"c": {"pattern": "checkerboard",
      "size": [8, 8], "reaction_diffusion": {}}}, "objects": [{"shape": "quad", "texture": "c"}],
      "filters": ["hw-nearest"]})")),
               InputError);
}

}  // namespace
}  // namespace tf::test
