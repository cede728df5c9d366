// Split screen and difference images with one compute dispatch.
#include "view/compositor.h"

#include "core/errors.h"
#include "view_types.h"
#include "vk/device.h"
#include "vk/shader_library.h"

namespace tf {

namespace {
constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // the renderer's colour target format
}

Compositor::Compositor(const Device& device, ShaderLibrary& shaders) : device_(device), shaders_(shaders) {
  if (!device.formatSupports(kFormat, VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT))
    throw DeviceError(device.name() + " cannot use R32G32B32A32_SFLOAT as a storage image (viewer compositor)");
}

void Compositor::resize(uint32_t width, uint32_t height) {
  if (width == width_ && height == height_) return;
  ImageDesc desc;
  desc.format = kFormat;
  desc.extent = {width, height, 1};
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  slots_[0] = Image(device_, desc);
  slots_[1] = Image(device_, desc);
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  output_ = Image(device_, desc);
  width_ = width;
  height_ = height;
}

void Compositor::prepare() {
  if (pipeline_) return;
  PipelineLayoutDesc layout;
  layout.bindings = {{COMPOSE_BINDING_CUSTOM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                     {COMPOSE_BINDING_HARDWARE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                     {COMPOSE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
  layout.push_constant_size = sizeof(gpu::ComposePush);
  pipeline_ = createComputePipeline(device_, shaders_.get(kShader).spirv, layout);
}

void Compositor::recordCapture(VkCommandBuffer cmd, const Image& source, bool hardware_slot) {
  const Image& slot = slots_[hardware_slot ? 1 : 0];
  imageBarrier(cmd, {slot.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
  VkImageCopy region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstSubresource = region.srcSubresource;
  region.extent = {width_, height_, 1};
  vkCmdCopyImage(cmd, source.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, slot.handle(),
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  imageBarrier(cmd, {slot.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
}

void Compositor::recordCompose(VkCommandBuffer cmd, uint32_t mode, float gain) {
  imageBarrier(cmd, {output_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
  pipeline_.bind(cmd);
  VkDescriptorImageInfo custom{VK_NULL_HANDLE, slots_[0].view(), VK_IMAGE_LAYOUT_GENERAL};
  VkDescriptorImageInfo hardware{VK_NULL_HANDLE, slots_[1].view(), VK_IMAGE_LAYOUT_GENERAL};
  VkDescriptorImageInfo out{VK_NULL_HANDLE, output_.view(), VK_IMAGE_LAYOUT_GENERAL};
  pipeline_.pushDescriptors(cmd, {writeImage(COMPOSE_BINDING_CUSTOM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &custom),
                                  writeImage(COMPOSE_BINDING_HARDWARE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &hardware),
                                  writeImage(COMPOSE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &out)});
  gpu::ComposePush push{mode, width_ / 2, gain, 0};
  pipeline_.pushConstants(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, groupCount(width_, COMPOSE_GROUP_SIZE), groupCount(height_, COMPOSE_GROUP_SIZE), 1);
  imageBarrier(cmd, {output_.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace tf
