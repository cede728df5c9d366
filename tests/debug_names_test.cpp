// Debug names (VK_EXT_debug_utils): a buffer given a name is named in the validation message
// about it, the buffers and images the texture builders and the viewer's compositor make carry
// their names, and naming pipelines and resources raises no validation message of its own.
#include <gtest/gtest.h>

#include "texture/procedural_texture.h"
#include "texture/sat_builder.h"
#include "view/compositor.h"
#include "vk/device.h"
#include "vk/pipeline_cache.h"
#include "vk/resources.h"
#include "vk/vk_check.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

using DebugNamesTest = VulkanTest;

// A device of its own: the messages the checks below provoke on purpose must not fail the
// suite's device.
std::unique_ptr<Device> deviceForDeliberateMessages() {
  DeviceOptions options;
  options.validation = true;
  return std::make_unique<Device>(options);
}

// Records (never submits) `misuse` into a command buffer of `device` and returns the validation
// message it raised ("" if none). `before` may record what the misuse needs first.
std::string messageAbout(const Device& device, const std::function<void(VkCommandBuffer)>& misuse,
                         const std::function<void(VkCommandBuffer)>& before = {}) {
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = device.queueFamily();
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(device.device(), &pool_info, nullptr, &pool));
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device.device(), &alloc, &cmd));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  if (before) before(cmd);
  const uint64_t count = device.validationMessageCount();
  misuse(cmd);
  const bool reported = device.validationMessageCount() > count;
  const std::string message = device.lastValidationMessage();
  VK_CHECK(vkEndCommandBuffer(cmd));
  vkDestroyCommandPool(device.device(), pool, nullptr);
  return reported ? message : "";
}

// The message about filling `buffer`, which lacks TRANSFER_DST (VUID-vkCmdFillBuffer-dstBuffer-00029).
std::string messageAboutFill(const Device& device, const Buffer& buffer) {
  return messageAbout(device, [&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, buffer.handle(), 0, 16, 0); });
}

// The message about clearing `image`, which lacks TRANSFER_DST (VUID-vkCmdClearColorImage-image-00002).
std::string messageAboutClear(const Device& device, const Image& image) {
  return messageAbout(device, [&](VkCommandBuffer cmd) {
    const VkClearColorValue black{};
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_GENERAL, &black, 1, &range);
  });
}

TEST_F(DebugNamesTest, ANamedBufferIsNamedInTheValidationMessageAboutIt) {
  auto device = deviceForDeliberateMessages();
  ASSERT_TRUE(device->namesObjects());
  Buffer buffer(*device, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false, "deliberately named buffer");
  const std::string message = messageAboutFill(*device, buffer);
  ASSERT_FALSE(message.empty()) << "the layer did not report the fill of a buffer without TRANSFER_DST";
  EXPECT_NE(message.find("deliberately named buffer"), std::string::npos) << message;
}

TEST_F(DebugNamesTest, SummedAreaTableBuffersAreNamed) {
  auto device = deviceForDeliberateMessages();
  SatTable table = createSatTable(*device, 5, 3, SatSource::Unorm8, SatEncoding::U32);
  SatScratch scratch = createSatScratch(*device, table);
  std::string message = messageAboutFill(*device, table.buffer);
  EXPECT_NE(message.find("summed-area table 5x3 u32"), std::string::npos) << message;
  message = messageAboutFill(*device, scratch.strip_sums);
  EXPECT_NE(message.find("summed-area table strip sums"), std::string::npos) << message;
  message = messageAboutFill(*device, scratch.row_totals);
  EXPECT_NE(message.find("summed-area table row totals"), std::string::npos) << message;
}

TEST_F(DebugNamesTest, ProceduralTextureBuffersAreNamed) {
  auto device = deviceForDeliberateMessages();
  TextureDesc desc;
  desc.name = "ramp";
  desc.size = {4, 4, 1};
  desc.procedural.pattern = ProceduralPattern::Ramp;
  Buffer texels(*device, 4 * 4 * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  ProceduralJob job;
  std::string message = messageAbout(
      *device, [&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, job.stops.handle(), 0, 16, 0); },
      [&](VkCommandBuffer cmd) { recordProceduralTexture(cmd, *device, shaders(), desc, texels, job); });
  EXPECT_NE(message.find("ramp stops of texture 'ramp'"), std::string::npos) << message;

  desc.name = "spots";
  desc.format = TexelFormat::Rgba32F;
  desc.color_space = ColorSpace::Linear;
  desc.procedural.pattern = ProceduralPattern::ReactionDiffusion;
  desc.procedural.reaction_diffusion.steps = 1;
  ProceduralJob simulation;
  prepareProceduralTexture(*device, shaders(), desc, simulation);
  for (int i = 0; i < 2; ++i) {
    message = messageAboutFill(*device, simulation.state[i]);
    EXPECT_NE(message.find("reaction-diffusion state " + std::to_string(i) + " of texture 'spots'"), std::string::npos)
        << message;
  }
}

TEST_F(DebugNamesTest, TheCompositorOutputIsNamed) {
  auto device = deviceForDeliberateMessages();
  Compositor compositor(*device, shaders());
  compositor.resize(4, 4);
  const std::string message = messageAboutClear(*device, compositor.output());
  EXPECT_NE(message.find("compositor output"), std::string::npos) << message;
}

TEST_F(DebugNamesTest, PipelinesAndResourcesAreNamedWithoutValidationMessages) {
  ASSERT_TRUE(device().namesObjects());
  ImageDesc desc;
  desc.extent = {4, 4, 1};
  desc.name = "a named image";
  Image image(device(), desc);
  Buffer buffer(device(), 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, "a named buffer");
  Buffer unnamed(device(), 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  const Pipeline& pipeline = device().pipelines().compute(shaders(), "texture/procedural.comp");
  EXPECT_TRUE(pipeline);
  // The fixture's TearDown asserts that none of this raised a validation message.
}

}  // namespace
}  // namespace tf::test
