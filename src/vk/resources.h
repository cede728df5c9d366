// GPU resources with owners: buffers (optionally host-mapped), images with views, samplers, and
// the synchronization2 barriers that move them between uses.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace tf {

class Device;

class Buffer {
 public:
  Buffer() = default;
  // host_visible buffers are mapped for their whole life (coherent memory). With
  // VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT in `usage` the buffer has a device address (shaders
  // reach it through buffer references, beyond maxStorageBufferRange).
  // `name` names it in validation messages (Device::setObjectName).
  Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible,
         const std::string& name = {});
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  VkDeviceAddress deviceAddress() const { return address_; }  // 0 without SHADER_DEVICE_ADDRESS
  template <class T>
  T* as() const {
    return static_cast<T*>(mapped_);
  }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  VkDeviceAddress address_ = 0;
};

struct ImageDesc {
  VkImageType type = VK_IMAGE_TYPE_2D;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkExtent3D extent{1, 1, 1};
  uint32_t mip_levels = 1;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  VkImageCreateFlags flags = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  std::string name;  // names the image and its view in validation messages; "" unnamed
};

// Number of levels in a full chain down to 1x1x1.
uint32_t fullMipLevelCount(VkExtent3D extent);
VkExtent3D mipExtent(VkExtent3D base, uint32_t level);
VkImageViewType viewTypeFor(VkImageType type);

class Image {
 public:
  Image() = default;
  Image(const Device& device, const ImageDesc& desc);
  ~Image();
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }  // all levels, the image's own format
  const ImageDesc& desc() const { return desc_; }

  // An extra view (caller destroys it): e.g. one mip level, or a UNORM view of an sRGB image.
  VkImageView createView(VkFormat format, uint32_t base_level, uint32_t level_count) const;

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  ImageDesc desc_;
};

// An owned VkImageView / VkSampler.
class ImageView {
 public:
  ImageView() = default;
  ImageView(VkDevice device, VkImageView view) : device_(device), view_(view) {}
  ~ImageView() {
    if (view_) vkDestroyImageView(device_, view_, nullptr);
  }
  ImageView(ImageView&& o) noexcept : device_(o.device_), view_(o.view_) { o.view_ = VK_NULL_HANDLE; }
  ImageView& operator=(ImageView&& o) noexcept;
  ImageView(const ImageView&) = delete;
  ImageView& operator=(const ImageView&) = delete;
  VkImageView handle() const { return view_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
};

class Sampler {
 public:
  Sampler() = default;
  Sampler(const Device& device, const VkSamplerCreateInfo& info);
  ~Sampler() {
    if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
  }
  Sampler(Sampler&& o) noexcept : device_(o.device_), sampler_(o.sampler_) { o.sampler_ = VK_NULL_HANDLE; }
  Sampler& operator=(Sampler&& o) noexcept;
  Sampler(const Sampler&) = delete;
  Sampler& operator=(const Sampler&) = delete;
  VkSampler handle() const { return sampler_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

struct ImageBarrier {
  VkImage image = VK_NULL_HANDLE;
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_GENERAL;
  VkPipelineStageFlags2 src_stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkAccessFlags2 src_access = 0;
  VkPipelineStageFlags2 dst_stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkAccessFlags2 dst_access = 0;
  uint32_t base_level = 0;
  uint32_t level_count = VK_REMAINING_MIP_LEVELS;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

void imageBarrier(VkCommandBuffer cmd, const ImageBarrier& barrier);
void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);
// A global memory barrier (all resources) between two stages.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

}  // namespace tf
