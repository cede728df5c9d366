// The descriptor-set path of devices without VK_KHR_push_descriptor (SwiftShader, several mobile
// drivers): on lavapipe with push descriptors hidden, every mode and builder draws the same image
// to the bit as with them, validation-clean, and every set a command buffer used goes back.
#include <gtest/gtest.h>

#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vk/descriptor_arena.h"
#include "vk/vk_check.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

class DescriptorSetsTest : public VulkanTest {
 protected:
  static void SetUpTestSuite() {
    VulkanTest::SetUpTestSuite();
    DeviceOptions options;
    options.validation = true;
    options.hide_push_descriptors = true;
    without_push_ = std::make_unique<Device>(options);
  }
  static void TearDownTestSuite() {
    without_push_.reset();
    VulkanTest::TearDownTestSuite();
  }
  static inline std::unique_ptr<Device> without_push_;
  TempDir dir_;
};

// Mip chain (compute), procedural texture (compute), summed-area table (compute, device
// addresses), G-buffer-free draws of hardware, custom and hardware-tap modes.
constexpr const char* kScene = R"({
  "image": {"width": 96, "height": 64},
  "camera": {"position": [0, 0.4, 1.5], "target": [0, 0, -2], "fov_y": 60, "near": 0.05},
  "textures": {"c": {"type": "procedural", "pattern": "checkerboard", "size": [128, 128]},
               "n": {"type": "procedural", "pattern": "noise", "size": [64, 64]}},
  "objects": [{"shape": "plane", "texture": "c", "transform": {"scale": [6, 1, 12]}, "uv_scale": [4, 8]},
              {"shape": "quad", "texture": "n", "transform": {"translate": [1.2, 0.6, -2], "scale": 0.8}}],
  "filters": ["hw-trilinear", "hw-aniso-8", "trilinear", "aniso-8", "ewa", "line", "hwtap-line", "sat"]
})";

TEST_F(DescriptorSetsTest, EveryModeDrawsTheSameImageAsWithPushDescriptors) {
  ASSERT_TRUE(device().capabilities().push_descriptors) << "lavapipe has VK_KHR_push_descriptor";
  ASSERT_FALSE(without_push_->capabilities().push_descriptors);
  SceneDesc scene = loadSceneFile(dir_.write("scene.json", kScene));
  const uint64_t messages_before = without_push_->validationMessageCount();
  SceneRenderer pushed(device(), shaders(), scene, scene.filters);
  SceneRenderer with_sets(*without_push_, shaders(), scene, scene.filters);
  for (const auto& mode : scene.filters) {
    SCOPED_TRACE(mode.name);
    RenderedImage a = pushed.render(mode);
    RenderedImage b = with_sets.render(mode);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    size_t differing = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) differing += a.rgba[i] != b.rgba[i];
    EXPECT_EQ(differing, 0u);
  }
  EXPECT_EQ(without_push_->validationMessageCount(), messages_before) << without_push_->lastValidationMessage();
  EXPECT_GE(without_push_->descriptorArena().poolCount(), 1u) << "the builds and draws took sets from the arena";
  EXPECT_EQ(without_push_->descriptorArena().liveSets(), 0u) << "every waited-for command buffer gave its sets back";
  EXPECT_EQ(device().descriptorArena().poolCount(), 0u) << "push descriptors need no sets";
}

// More sets for one command buffer than a pool holds all succeed (a second pool opens where the
// driver holds a pool to its maxSets; lavapipe does not); releasing the command buffer returns all
// of them, and the pools are reused afterwards.
TEST_F(DescriptorSetsTest, ArenaOpensPoolsAsNeededAndReleasesPerCommandBuffer) {
  VkDevice vk = without_push_->device();
  VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = 1;
  info.pBindings = &binding;
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(vk, &info, nullptr, &layout));
  DescriptorArena arena(vk);
  // Command buffer handles only key the arena's records; these two are never recorded.
  auto first = reinterpret_cast<VkCommandBuffer>(uintptr_t(0x10));
  auto second = reinterpret_cast<VkCommandBuffer>(uintptr_t(0x20));
  for (int i = 0; i < 300; ++i) EXPECT_NE(arena.allocate(first, layout), VkDescriptorSet(VK_NULL_HANDLE));
  for (int i = 0; i < 10; ++i) arena.allocate(second, layout);
  EXPECT_EQ(arena.liveSets(), 310u);
  const size_t pools = arena.poolCount();
  EXPECT_GE(pools, 1u);
  EXPECT_LE(pools, 2u);
  arena.releaseSets(first);
  EXPECT_EQ(arena.liveSets(), 10u);
  for (int i = 0; i < 300; ++i) arena.allocate(first, layout);
  EXPECT_EQ(arena.poolCount(), pools) << "freed sets are allocated again before a new pool opens";
  arena.releaseSets(first);
  arena.releaseSets(second);
  EXPECT_EQ(arena.liveSets(), 0u);
  vkDestroyDescriptorSetLayout(vk, layout, nullptr);
}

}  // namespace
}  // namespace tf::test
