// Colour and depth targets, dynamic rendering into them and their timed readback (see
// render_target.h).
#include "render/render_target.h"

#include <cstring>

#include "vk/device.h"
#include "vk/vk_check.h"

namespace tf {

RenderTarget::RenderTarget(const Device& device, uint32_t width, uint32_t height)
    : device_(device), width_(width), height_(height) {
  ImageDesc color;
  color.format = kColorFormat;
  color.extent = {width, height, 1};
  color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  color.name = "scene colour target";
  color_ = Image(device, color);
  ImageDesc depth;
  depth.format = kDepthFormat;
  depth.extent = color.extent;
  depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  depth.name = "scene depth target";
  depth_ = Image(device, depth);
  readback_ =
      Buffer(device, VkDeviceSize(width) * height * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "scene readback");
  VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  query_info.queryCount = 2;
  VK_CHECK(vkCreateQueryPool(device.device(), &query_info, nullptr, &queries_));
  device.setObjectName(VK_OBJECT_TYPE_QUERY_POOL, queries_, "scene draw timestamps");
}

RenderTarget::~RenderTarget() {
  if (queries_) vkDestroyQueryPool(device_.device(), queries_, nullptr);
}

void RenderTarget::beginRendering(VkCommandBuffer cmd, const glm::vec4& clear_color) const {
  imageBarrier(cmd, {color_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
  imageBarrier(cmd, {depth_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, 0,
                     1, VK_IMAGE_ASPECT_DEPTH_BIT});
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = color_.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  std::memcpy(color.clearValue.color.float32, &clear_color, sizeof(float) * 4);
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depth_.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {width_, height_}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  VkViewport viewport{0, float(height_), float(width_), -float(height_), 0, 1};
  VkRect2D scissor{{0, 0}, {width_, height_}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void RenderTarget::endRendering(VkCommandBuffer cmd) const {
  vkCmdEndRendering(cmd);
  imageBarrier(cmd, {color_.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

RenderedImage RenderTarget::renderTimed(const std::function<void(VkCommandBuffer)>& record,
                                        const std::string& untrusted) const {
  RenderedImage result;
  result.width = width_;
  result.height = height_;
  result.wall_ms =
      1e3 * device_.submitAndWaitLimited(
                [&](VkCommandBuffer cmd) {
                  vkCmdResetQueryPool(cmd, queries_, 0, 2);
                  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries_, 0);
                  record(cmd);
                  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, queries_, 1);
                  VkBufferImageCopy region{};
                  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                  region.imageExtent = {width_, height_, 1};
                  vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(),
                                         1, &region);
                  bufferBarrier(cmd, readback_.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
                },
                untrusted);
  uint64_t stamps[2] = {0, 0};
  VK_CHECK(vkGetQueryPoolResults(device_.device(), queries_, 0, 2, sizeof(stamps), stamps, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  result.gpu_ms = double(stamps[1] - stamps[0]) * device_.properties().limits.timestampPeriod * 1e-6;
  result.rgba.resize(size_t(width_) * height_ * 4);
  std::memcpy(result.rgba.data(), readback_.mapped(), result.rgba.size() * sizeof(float));
  return result;
}

}  // namespace tf
