// Turns a failed VkResult into a DeviceError with the call, file and line.
#include "vk/vk_check.h"

#include "core/errors.h"

namespace tf {

const char* vkResultName(VkResult result) {
  switch (result) {
#define TF_CASE(r) \
  case r: return #r;
    TF_CASE(VK_SUCCESS)
    TF_CASE(VK_NOT_READY)
    TF_CASE(VK_TIMEOUT)
    TF_CASE(VK_INCOMPLETE)
    TF_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    TF_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    TF_CASE(VK_ERROR_INITIALIZATION_FAILED)
    TF_CASE(VK_ERROR_DEVICE_LOST)
    TF_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    TF_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    TF_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    TF_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    TF_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    TF_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    TF_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    TF_CASE(VK_ERROR_FRAGMENTED_POOL)
    TF_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    TF_CASE(VK_ERROR_SURFACE_LOST_KHR)
    TF_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    TF_CASE(VK_SUBOPTIMAL_KHR)
    TF_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef TF_CASE
    default: return "VK_ERROR_UNKNOWN";
  }
}

void throwVulkanError(VkResult result, const char* call, const char* file, int line) {
  throw DeviceError(std::string(call) + " failed with " + vkResultName(result) + " at " + file + ":" +
                    std::to_string(line));
}

}  // namespace tf
