// The Vulkan instance, the optional Khronos validation layer with a message counter, the choice
// of physical device (lavapipe by default), the logical device and its one queue.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace tf {

class DescriptorArena;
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
  // The same for VK_KHR_push_descriptor (TEXFILTER_TEST_HIDE_FEATURES=pushDescriptors): the
  // descriptor-set path of devices without it, tested on lavapipe too.
  bool hide_push_descriptors = false;
};

// What an optional device feature texfilter uses is there for, and whether this device has it.
// Core Vulkan 1.3 is all that is required; each of these has another path or belongs to a few
// modes (`texfilter devices` prints the table).
struct DeviceCapabilities {
  bool push_descriptors = false;  // VK_KHR_push_descriptor; else descriptor sets (vk/descriptor_arena.h)
  bool float64 = false;           // shaderFloat64
  bool int64 = false;             // shaderInt64
  bool float16 = false;           // shaderFloat16
  bool buffer_device_address = false;
  bool sampler_anisotropy = false;
  // fp64, int64 and buffer device addresses: the summed-area tables (the `sat` mode,
  // `texfilter sat`, sat-accuracy) and the ground truth's pixel integrals.
  bool fp64Tables() const { return float64 && int64 && buffer_device_address; }
  // Those of the three the device lacks, comma-separated ("" when it has them all).
  std::string fp64TablesLack() const;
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
  const DeviceCapabilities& capabilities() const { return capabilities_; }
  // Where the device has no push descriptors, Pipeline::pushDescriptors allocates its sets here;
  // whoever waits for a command buffer releases its sets (submitAndWait does).
  DescriptorArena& descriptorArena() const;
  std::string name() const { return properties_.deviceName; }

  // Records commands with `record`, submits them and waits for completion. Returns the wall-clock
  // seconds from submit to fence signal.
  double submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;
  // The same for work that may not end (a scene-declared filter's draw): past
  // DeviceOptions::untrusted_draw_limit_s seconds the process prints one line naming `what` and
  // exits with 3 at once (the device cannot be waited for or destroyed while the draw runs;
  // temporary files are removed first).
  double submitAndWaitLimited(const std::function<void(VkCommandBuffer)>& record, const std::string& what) const;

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

  // The index of the first device with DeviceCapabilities::fp64Tables(), if any.
  static std::optional<uint32_t> firstWithFp64Tables();
  // The same, each followed by the optional features it lacks and the path texfilter takes there.
  static std::vector<std::string> describeDevices();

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
  DeviceCapabilities capabilities_;
  std::unique_ptr<DescriptorArena> descriptor_arena_;
  double untrusted_draw_limit_s_ = 60;
  std::atomic<uint64_t> validation_messages_{0};
  mutable std::mutex last_message_mutex_;
  std::string last_message_;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
  mutable std::unique_ptr<PipelineCache> pipelines_;
};

}  // namespace tf
