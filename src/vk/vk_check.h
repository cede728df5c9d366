// VK_CHECK: every VkResult is checked in every build type; a failure throws DeviceError naming
// the call, the file and the line.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace tf {

const char* vkResultName(VkResult result);
[[noreturn]] void throwVulkanError(VkResult result, const char* call, const char* file, int line);

}  // namespace tf

#define VK_CHECK(call)                                                                                       \
  do {                                                                                                       \
    VkResult vk_check_result_ = (call);                                                                      \
    if (vk_check_result_ != VK_SUCCESS) ::tf::throwVulkanError(vk_check_result_, #call, __FILE__, __LINE__); \
  } while (0)
