// Swapchain creation and recreation, acquire and present.
#include "view/swapchain.h"

#include <algorithm>
#include <iostream>

#include "core/errors.h"
#include "vk/device.h"
#include "vk/vk_check.h"

namespace tf {

Swapchain::Swapchain(const Device& device, VkSurfaceKHR surface) : device_(device), surface_(surface) {
  VkBool32 supported = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.queueFamily(), surface, &supported));
  if (!supported) {
    vkDestroySurfaceKHR(device.instance(), surface_, nullptr);
    throw DeviceError(device.name() + " cannot present to this window from its graphics queue");
  }
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, formats.data()));
  // sRGB formats: the blit from the linear float image then encodes, as the PNG writer does.
  const VkFormatFeatureFlags2 needed = VK_FORMAT_FEATURE_2_BLIT_DST_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT;
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB}) {
    for (const auto& f : formats)
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR &&
          device.formatSupports(wanted, needed)) {
        format_ = f.format;
        color_space_ = f.colorSpace;
      }
    if (format_ != VK_FORMAT_UNDEFINED) break;
  }
  if (format_ == VK_FORMAT_UNDEFINED) {
    for (const auto& f : formats)
      if (device.formatSupports(f.format, needed)) {
        format_ = f.format;
        color_space_ = f.colorSpace;
        std::cerr << "view: no sRGB swapchain format; colours will look darker than in the PNG files\n";
        break;
      }
  }
  if (format_ == VK_FORMAT_UNDEFINED) {
    vkDestroySurfaceKHR(device.instance(), surface_, nullptr);
    throw DeviceError("the window's surface offers no format that can be a blit target");
  }
}

Swapchain::~Swapchain() {
  vkDeviceWaitIdle(device_.device());
  destroySwapchain(swapchain_);
  vkDestroySurfaceKHR(device_.instance(), surface_, nullptr);
}

void Swapchain::destroySwapchain(VkSwapchainKHR swapchain) {
  for (VkSemaphore s : render_finished_) vkDestroySemaphore(device_.device(), s, nullptr);
  render_finished_.clear();
  if (swapchain) vkDestroySwapchainKHR(device_.device(), swapchain, nullptr);
}

bool Swapchain::recreate(VkExtent2D framebuffer) {
  VK_CHECK(vkDeviceWaitIdle(device_.device()));
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) {
    destroySwapchain(swapchain_);
    swapchain_ = VK_NULL_HANDLE;
    return false;
  }
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
    throw DeviceError("the window's swapchain images cannot be transfer destinations");

  uint32_t image_count = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount) image_count = std::min(image_count, caps.maxImageCount);
  VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if (!(caps.supportedCompositeAlpha & alpha))
    for (uint32_t bit = 1; bit <= VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR; bit <<= 1)
      if (caps.supportedCompositeAlpha & bit) {
        alpha = VkCompositeAlphaFlagBitsKHR(bit);
        break;
      }

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = image_count;
  info.imageFormat = format_;
  info.imageColorSpace = color_space_;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = alpha;
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported; paces the loop to the display
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSwapchainKHR(device_.device(), &info, nullptr, &created));
  destroySwapchain(swapchain_);
  swapchain_ = created;
  extent_ = extent;
  ++recreations_;

  uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(device_.device(), swapchain_, &count, nullptr));
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device_.device(), swapchain_, &count, images_.data()));
  VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  render_finished_.resize(count);
  for (auto& s : render_finished_) VK_CHECK(vkCreateSemaphore(device_.device(), &semaphore_info, nullptr, &s));
  return true;
}

Swapchain::Status Swapchain::acquire(VkSemaphore signal, uint32_t* index) {
  VkResult result = vkAcquireNextImageKHR(device_.device(), swapchain_, UINT64_MAX, signal, VK_NULL_HANDLE, index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return Status::OutOfDate;
  if (result == VK_SUBOPTIMAL_KHR) return Status::Suboptimal;
  VK_CHECK(result);
  return Status::Ok;
}

Swapchain::Status Swapchain::present(uint32_t index) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &render_finished_[index];
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &index;
  VkResult result = vkQueuePresentKHR(device_.queue(), &info);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return Status::OutOfDate;
  if (result == VK_SUBOPTIMAL_KHR) return Status::Suboptimal;
  VK_CHECK(result);
  return Status::Ok;
}

bool Swapchain::surfaceSizeChanged() const {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps));
  return caps.currentExtent.width != UINT32_MAX &&
         (caps.currentExtent.width != extent_.width || caps.currentExtent.height != extent_.height);
}

}  // namespace tf
