// Debug names (VK_EXT_debug_utils): a buffer given a name is named in the validation message
// about it, and naming pipelines and resources raises no validation message of its own.
#include <gtest/gtest.h>

#include "vk/device.h"
#include "vk/pipeline_cache.h"
#include "vk/resources.h"
#include "vk/vk_check.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

using DebugNamesTest = VulkanTest;

TEST_F(DebugNamesTest, ANamedBufferIsNamedInTheValidationMessageAboutIt) {
  // A device of its own: the message below is deliberate and must not fail the suite's device.
  DeviceOptions options;
  options.validation = true;
  Device device(options);
  ASSERT_TRUE(device.namesObjects());
  Buffer buffer(device, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false, "deliberately named buffer");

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
  const uint64_t before = device.validationMessageCount();
  // Recorded, never submitted: the buffer lacks TRANSFER_DST (VUID-vkCmdFillBuffer-dstBuffer-00029).
  vkCmdFillBuffer(cmd, buffer.handle(), 0, 256, 0);
  const uint64_t after = device.validationMessageCount();
  const std::string message = device.lastValidationMessage();
  VK_CHECK(vkEndCommandBuffer(cmd));
  vkDestroyCommandPool(device.device(), pool, nullptr);

  ASSERT_GT(after, before) << "the layer did not report the fill of a buffer without TRANSFER_DST";
  EXPECT_NE(message.find("deliberately named buffer"), std::string::npos) << message;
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
