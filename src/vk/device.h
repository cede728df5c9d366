// The Vulkan instance, the optional Khronos validation layer with a message counter, the choice
// of physical device (lavapipe by default), the logical device and its one queue.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace tf {

class PipelineCache;

struct DeviceOptions {
  std::string device_selector;                   // "" = lavapipe if present, else an index or a name part
  bool validation = false;                       // enable VK_LAYER_KHRONOS_validation
  bool verbose = false;                          // print the chosen device
  std::vector<const char*> instance_extensions;  // e.g. the ones GLFW needs for a window
  bool swapchain = false;                        // enable VK_KHR_swapchain on the device
  // The longest a draw of a scene-declared (untrusted) filter may take; past it the program
  // stops (exit 3): a shader that loops for ever cannot hang it.
  double untrusted_draw_limit_s = 60;
  // Makes the device look as if it had no anisotropic filtering (lavapipe has it, and no other
  // device is at hand in CI): the tests of the fallback set it through the command line's
  // TEXFILTER_TEST_HIDE_FEATURES=samplerAnisotropy (cli/global_options.cpp).
  bool hide_sampler_anisotropy = false;
};

class Device {
 public:
  explicit Device(const DeviceOptions& options);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceFeatures& features() const { return features_; }
  // maxMemoryAllocationSize (VkPhysicalDeviceMaintenance3Properties, Vulkan 1.1): the largest
  // single allocation the device promises.
  uint64_t maxAllocationSize() const { return max_allocation_size_; }
  bool isLavapipe() const { return is_lavapipe_; }
  std::string name() const { return properties_.deviceName; }

  // Records commands with `record`, submits them and waits for completion. Returns the wall-clock
  // seconds from submit to fence signal.
  double submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;
  // The same for work that may not end (a scene-declared filter's draw): past
  // untrustedDrawLimit() seconds the process prints one line naming `what` and exits with 3 at
  // once (the device cannot be waited for or destroyed while the draw runs; temporary files are
  // removed first).
  double submitAndWaitLimited(const std::function<void(VkCommandBuffer)>& record, const std::string& what) const;
  double untrustedDrawLimit() const { return untrusted_draw_limit_s_; }
  // robustBufferAccess / robustImageAccess are on (where the device offers them).
  bool robustAccess() const { return robust_access_; }

  uint32_t findMemoryType(uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  // A type with `preferred` if there is one, else one with `required`.
  uint32_t findMemoryTypePreferring(uint32_t type_bits, VkMemoryPropertyFlags preferred,
                                    VkMemoryPropertyFlags required) const;
  bool formatSupports(VkFormat format, VkFormatFeatureFlags2 features, bool optimal_tiling = true) const;

  // Validation messages (warnings and errors) seen so far; tests assert it stays 0.
  uint64_t validationMessageCount() const { return validation_messages_.load(); }
  // The text of the last of them ("" before the first).
  std::string lastValidationMessage() const;

  // Names a Vulkan object for validation messages (vkSetDebugUtilsObjectNameEXT); a no-op where
  // VK_EXT_debug_utils is not enabled (it is with validation) or `name` is empty.
  void setObjectName(VkObjectType type, uint64_t handle, const std::string& name) const;
  template <class Handle>
  void setObjectName(VkObjectType type, Handle handle, const std::string& name) const {
    setObjectName(type, (uint64_t)handle, name);  // dispatchable handles are pointers, the rest may be
  }
  bool namesObjects() const { return set_object_name_ != nullptr; }
  bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }

  // Every pipeline made on this device, shared by all its users (vk/pipeline_cache.h); its
  // pipelines are destroyed before the device.
  PipelineCache& pipelines() const;

  // Lists the devices the loader sees, one "index: name (type)" line each.
  static std::vector<std::string> listDevices();

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                      VkDebugUtilsMessageTypeFlagsEXT types,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  void createInstance(const DeviceOptions& options);
  void choosePhysicalDevice(const std::string& selector);
  void createDevice(const DeviceOptions& options);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  uint64_t max_allocation_size_ = 0;
  VkPhysicalDeviceFeatures features_{};
  bool is_lavapipe_ = false;
  bool robust_access_ = false;
  double untrusted_draw_limit_s_ = 60;
  std::atomic<uint64_t> validation_messages_{0};
  mutable std::mutex last_message_mutex_;
  std::string last_message_;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
  mutable std::unique_ptr<PipelineCache> pipelines_;
};

}  // namespace tf
