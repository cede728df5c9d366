// The window's swapchain: FIFO presentation of blit-written (TRANSFER_DST) images, recreated on
// resize, with one present-wait semaphore per image. Acquire and present report OUT_OF_DATE and
// SUBOPTIMAL as values (the viewer recreates); every other failure throws through VK_CHECK.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace tf {

class Device;

class Swapchain {
 public:
  // Takes ownership of `surface` (destroyed with the swapchain). Throws DeviceError when the
  // device's queue cannot present to it or its images cannot be blit targets.
  Swapchain(const Device& device, VkSurfaceKHR surface);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // (Re)creates the swapchain for a framebuffer size; waits for the device to be idle. Returns
  // false (and keeps no swapchain) when the window has no area, e.g. while minimised.
  bool recreate(VkExtent2D framebuffer);
  bool valid() const { return swapchain_ != VK_NULL_HANDLE; }

  enum class Status { Ok, Suboptimal, OutOfDate };
  // Acquires the next image, signalling `signal` when it is ready.
  Status acquire(VkSemaphore signal, uint32_t* index);
  // Presents image `index` once renderFinished(index) is signalled.
  Status present(uint32_t index);

  VkSemaphore renderFinished(uint32_t index) const { return render_finished_[index]; }
  VkImage image(uint32_t index) const { return images_[index]; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  // True when the surface's size no longer matches the swapchain (some WSIs report no error).
  bool surfaceSizeChanged() const;
  uint32_t recreations() const { return recreations_; }

 private:
  void destroySwapchain(VkSwapchainKHR swapchain);

  const Device& device_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR color_space_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkExtent2D extent_{0, 0};
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> render_finished_;
  uint32_t recreations_ = 0;
};

}  // namespace tf
