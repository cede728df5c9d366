// Instance, validation layer, device choice and the logical device.
#include "vk/device.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string_view>
#include <utility>

#include "core/errors.h"
#include "core/temporary_files.h"
#include "core/terminal_text.h"
#include "vk/descriptor_arena.h"
#include "vk/pipeline_cache.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kInstallHint =
    "install lavapipe and the Vulkan loader: apt-get install mesa-vulkan-drivers libvulkan1";

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

bool layerAvailable(const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

VkInstance createBareInstance(const std::vector<const char*>& layers, const std::vector<const char*>& extensions,
                              const void* next) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "texfilter";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = next;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  VkResult result = vkCreateInstance(&info, nullptr, &instance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
    throw DeviceError(std::string("no Vulkan 1.3 driver could be loaded (") + vkResultName(result) + "); " +
                      kInstallHint);
  VK_CHECK(result);
  return instance;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
  return devices;
}

bool hasExtension(VkPhysicalDevice physical, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> available(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, available.data()));
  return std::any_of(available.begin(), available.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

DeviceCapabilities probeCapabilities(VkPhysicalDevice physical) {
  VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features12};
  vkGetPhysicalDeviceFeatures2(physical, &features);
  DeviceCapabilities c;
  c.push_descriptors = hasExtension(physical, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
  c.float64 = features.features.shaderFloat64;
  c.int64 = features.features.shaderInt64;
  c.float16 = features12.shaderFloat16;
  c.buffer_device_address = features12.bufferDeviceAddress;
  c.sampler_anisotropy = features.features.samplerAnisotropy;
  return c;
}

// One line per optional feature the device lacks, saying what texfilter does instead.
std::vector<std::string> describeLacks(const DeviceCapabilities& c) {
  std::vector<std::string> lines;
  if (!c.push_descriptors)
    lines.push_back("lacks VK_KHR_push_descriptor: descriptor sets, allocated per command buffer, take their place");
  if (!c.fp64Tables())
    lines.push_back("lacks " + c.fp64TablesLack() +
                    ": no summed-area tables here (mode sat, texfilter sat and sat-accuracy), and bench draws its "
                    "ground truth on a device that has them; every other mode and command runs");
  if (!c.float16) lines.push_back("lacks shaderFloat16: not needed (no shader uses it)");
  if (!c.sampler_anisotropy) lines.push_back("lacks samplerAnisotropy: the hw-aniso-* modes do not run here");
  return lines;
}

}  // namespace

Device::Device(const DeviceOptions& options) {
  createInstance(options);
  choosePhysicalDevice(options.device_selector);
  if (options.hide_sampler_anisotropy) features_.samplerAnisotropy = VK_FALSE;
  createDevice(options);
  descriptor_arena_ = std::make_unique<DescriptorArena>(device_);
  if (options.verbose) {
    std::cerr << "device: " << properties_.deviceName << " (" << deviceTypeName(properties_.deviceType) << ", Vulkan "
              << VK_API_VERSION_MAJOR(properties_.apiVersion) << "." << VK_API_VERSION_MINOR(properties_.apiVersion)
              << "." << VK_API_VERSION_PATCH(properties_.apiVersion) << ")"
              << (validationEnabled() ? ", validation on" : "") << "\n";
  }
}

std::string DeviceCapabilities::fp64TablesLack() const {
  std::string lacks;
  for (auto [has, name] : {std::pair{float64, "shaderFloat64"}, std::pair{int64, "shaderInt64"},
                           std::pair{buffer_device_address, "bufferDeviceAddress"}})
    if (!has) lacks += (lacks.empty() ? "" : ", ") + std::string(name);
  return lacks;
}

DescriptorArena& Device::descriptorArena() const { return *descriptor_arena_; }

PipelineCache& Device::pipelines() const {
  if (!pipelines_) pipelines_ = std::make_unique<PipelineCache>(*this);
  return *pipelines_;
}

Device::~Device() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    pipelines_.reset();
    descriptor_arena_.reset();
    vkDestroyFence(device_, fence_, nullptr);
    vkDestroyCommandPool(device_, command_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

VKAPI_ATTR VkBool32 VKAPI_CALL Device::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* self = static_cast<Device*>(user);
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    const char* message = data && data->pMessage ? data->pMessage : "(no message)";
    {
      std::lock_guard lock(self->last_message_mutex_);
      self->last_message_ = message;
    }
    self->validation_messages_.fetch_add(1);
    std::cerr << "validation: " << message << "\n";
  }
  return VK_FALSE;
}

void Device::createInstance(const DeviceOptions& options) {
  std::vector<const char*> layers;
  std::vector<const char*> extensions = options.instance_extensions;
  bool validation = options.validation;
  if (validation) {
    if (!layerAvailable(kValidationLayer))
      throw DeviceError(std::string("validation requested but ") + kValidationLayer +
                        " is not installed: apt-get install vulkan-validationlayers");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &Device::debugCallback;
  messenger_info.pUserData = this;
  instance_ = createBareInstance(layers, extensions, validation ? &messenger_info : nullptr);
  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw DeviceError("vkCreateDebugUtilsMessengerEXT is missing although validation is on");
    VK_CHECK(create(instance_, &messenger_info, nullptr, &messenger_));
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
  }
}

std::string Device::lastValidationMessage() const {
  std::lock_guard lock(last_message_mutex_);
  return last_message_;
}

void Device::setObjectName(VkObjectType type, uint64_t handle, const std::string& name) const {
  if (!set_object_name_ || name.empty() || !handle) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  VK_CHECK(set_object_name_(device_, &info));
}

void Device::choosePhysicalDevice(const std::string& selector) {
  auto devices = physicalDevices(instance_);
  if (devices.empty()) throw DeviceError(std::string("no Vulkan device found; ") + kInstallHint);
  auto driverId = [](VkPhysicalDevice d) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(d, &props);
    return driver.driverID;
  };
  auto nameOf = [](VkPhysicalDevice d) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    return std::string(p.deviceName);
  };
  if (selector.empty()) {
    physical_ = devices.front();
    for (auto d : devices)
      if (driverId(d) == VK_DRIVER_ID_MESA_LLVMPIPE) {
        physical_ = d;
        break;
      }
  } else if (std::all_of(selector.begin(), selector.end(), ::isdigit)) {
    size_t index = std::stoul(selector);
    if (index >= devices.size())
      throw InputError("--device: index " + selector + " out of range; " + std::to_string(devices.size()) +
                       " device(s) found (texfilter devices lists them)");
    physical_ = devices[index];
  } else {
    for (auto d : devices)
      if (lower(nameOf(d)).find(lower(selector)) != std::string::npos) {
        physical_ = d;
        break;
      }
    if (!physical_)
      throw InputError("--device: no device name contains '" + selector + "' (texfilter devices lists them)");
  }
  vkGetPhysicalDeviceProperties(physical_, &properties_);
  VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &m3};
  vkGetPhysicalDeviceProperties2(physical_, &properties2);
  max_allocation_size_ = m3.maxMemoryAllocationSize;
  vkGetPhysicalDeviceFeatures(physical_, &features_);
  if (properties_.apiVersion < VK_API_VERSION_1_3)
    throw DeviceError(std::string(properties_.deviceName) + " supports only Vulkan " +
                      std::to_string(VK_API_VERSION_MAJOR(properties_.apiVersion)) + "." +
                      std::to_string(VK_API_VERSION_MINOR(properties_.apiVersion)) + "; texfilter needs 1.3; " +
                      kInstallHint);
}

void Device::createDevice(const DeviceOptions& options) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
  bool found = false;
  for (uint32_t i = 0; i < count; ++i) {
    VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if ((families[i].queueFlags & need) == need && families[i].timestampValidBits > 0) {
      queue_family_ = i;
      found = true;
      break;
    }
  }
  if (!found) throw DeviceError(name() + " has no graphics+compute queue with timestamps");

  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &features13};
  VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features12};
  vkGetPhysicalDeviceFeatures2(physical_, &supported);
  if (!features13.dynamicRendering || !features13.synchronization2)
    throw DeviceError(name() + " lacks dynamicRendering or synchronization2; " + kInstallHint);

  VkPhysicalDeviceVulkan13Features enable13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  enable13.dynamicRendering = VK_TRUE;
  enable13.synchronization2 = VK_TRUE;
  enable13.maintenance4 = features13.maintenance4;
  // Out-of-bounds reads of a scene's own (untrusted) filter return zeros instead of other memory.
  enable13.robustImageAccess = features13.robustImageAccess;
  VkPhysicalDeviceVulkan12Features enable12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &enable13};
  enable12.hostQueryReset = features12.hostQueryReset;
  enable12.scalarBlockLayout = features12.scalarBlockLayout;
  enable12.shaderFloat16 = features12.shaderFloat16;
  enable12.bufferDeviceAddress = features12.bufferDeviceAddress;  // SAT tables beyond maxStorageBufferRange
  VkPhysicalDeviceFeatures2 enable{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &enable12};
  enable.features.samplerAnisotropy = features_.samplerAnisotropy;
  enable.features.robustBufferAccess = features_.robustBufferAccess;
  untrusted_draw_limit_s_ = options.untrusted_draw_limit_s;
  enable.features.shaderFloat64 = features_.shaderFloat64;
  enable.features.shaderInt64 = features_.shaderInt64;
  enable.features.fragmentStoresAndAtomics = features_.fragmentStoresAndAtomics;
  enable.features.shaderStorageImageWriteWithoutFormat = features_.shaderStorageImageWriteWithoutFormat;

  capabilities_ = probeCapabilities(physical_);
  if (options.hide_push_descriptors) capabilities_.push_descriptors = false;
  capabilities_.sampler_anisotropy = features_.samplerAnisotropy;
  std::vector<const char*> extensions;
  if (capabilities_.push_descriptors) extensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
  // The window's one required extension, named before vkCreateDevice would fail with a bare
  // VK_ERROR_EXTENSION_NOT_PRESENT.
  if (options.swapchain) {
    if (!hasExtension(physical_, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
      throw DeviceError(name() + " lacks " VK_KHR_SWAPCHAIN_EXTENSION_NAME
                                 ", which the window needs; pick another "
                                 "device with --device ('texfilter devices' lists them)");
    extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  }

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enable};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VK_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence_));
}

double Device::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
  return submitAndWaitLimited(record, "");
}

double Device::submitAndWaitLimited(const std::function<void(VkCommandBuffer)>& record, const std::string& what) const {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = command_pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
  // Runs once the command buffer has completed, or when recording or submitting threw (then it
  // was never pending): the descriptor sets it used go back with it.
  struct Free {
    VkDevice d;
    VkCommandPool p;
    VkCommandBuffer c;
    DescriptorArena& sets;
    ~Free() {
      sets.releaseSets(c);
      vkFreeCommandBuffers(d, p, 1, &c);
    }
  } free_guard{device_, command_pool_, cmd, *descriptor_arena_};

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));

  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  VK_CHECK(vkResetFences(device_, 1, &fence_));
  auto start = std::chrono::steady_clock::now();
  VK_CHECK(vkQueueSubmit2(queue_, 1, &submit, fence_));
  if (what.empty()) {
    VK_CHECK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
  } else {
    const double limit = std::max(untrusted_draw_limit_s_, 0.001);
    VkResult waited = vkWaitForFences(device_, 1, &fence_, VK_TRUE, uint64_t(limit * 1e9));
    if (waited == VK_TIMEOUT) {
      std::fprintf(stderr, "texfilter: %s did not finish within %g s (a shader loop that never ends?); stopping\n",
                   terminalText(what).c_str(), limit);
      std::fflush(stderr);
      removeTemporaryFiles();
      std::_Exit(3);  // no destructor may wait for the device now
    }
    VK_CHECK(waited);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

uint32_t Device::findMemoryTypePreferring(uint32_t type_bits, VkMemoryPropertyFlags preferred,
                                          VkMemoryPropertyFlags required) const {
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & preferred) == preferred) return i;
  return findMemoryType(type_bits, required);
}

uint32_t Device::findMemoryType(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & flags) == flags) return i;
  throw DeviceError(name() + " has no memory type with the required properties");
}

bool Device::formatSupports(VkFormat format, VkFormatFeatureFlags2 features, bool optimal_tiling) const {
  VkFormatProperties3 props3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
  VkFormatProperties2 props{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &props3};
  vkGetPhysicalDeviceFormatProperties2(physical_, format, &props);
  VkFormatFeatureFlags2 have = optimal_tiling ? props3.optimalTilingFeatures : props3.linearTilingFeatures;
  return (have & features) == features;
}

std::optional<uint32_t> Device::firstWithFp64Tables() {
  VkInstance instance = createBareInstance({}, {}, nullptr);
  std::optional<uint32_t> found;
  auto devices = physicalDevices(instance);
  for (uint32_t i = 0; i < devices.size() && !found; ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    if (p.apiVersion >= VK_API_VERSION_1_3 && probeCapabilities(devices[i]).fp64Tables()) found = i;
  }
  vkDestroyInstance(instance, nullptr);
  return found;
}

std::vector<std::string> Device::describeDevices() {
  VkInstance instance = createBareInstance({}, {}, nullptr);
  std::vector<std::string> lines;
  auto devices = physicalDevices(instance);
  for (size_t i = 0; i < devices.size(); ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    lines.push_back(std::to_string(i) + ": " + p.deviceName + " (" + deviceTypeName(p.deviceType) + ", Vulkan " +
                    std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                    std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + ")");
    if (p.apiVersion < VK_API_VERSION_1_3) {
      lines.push_back("   below Vulkan 1.3: texfilter cannot use it");
      continue;
    }
    std::vector<std::string> lacks = describeLacks(probeCapabilities(devices[i]));
    if (lacks.empty()) lines.push_back("   has every optional feature texfilter uses");
    for (const auto& lack : lacks) lines.push_back("   " + lack);
  }
  vkDestroyInstance(instance, nullptr);
  return lines;
}

}  // namespace tf
