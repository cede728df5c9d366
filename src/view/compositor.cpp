// Split screen, difference and single images with their text in one compute dispatch.
#include "view/compositor.h"

#include <algorithm>
#include <cstring>

#include "core/errors.h"
#include "view/glyph_atlas.h"
#include "view_types.h"
#include "vk/device.h"
#include "vk/pipeline_cache.h"
#include "vk/shader_library.h"

namespace tf {

namespace {
constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // the renderer's colour target format
}

Compositor::Compositor(const Device& device, ShaderLibrary& shaders) : device_(device), shaders_(shaders) {
  if (!device.formatSupports(kFormat, VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT))
    throw DeviceError(device.name() + " cannot use R32G32B32A32_SFLOAT as a storage image (viewer compositor)");
  std::vector<float> atlas = rasterizeGlyphAtlas(&text_missing_);
  glyphs_ =
      Buffer(device, atlas.size() * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, "compositor glyph atlas");
  std::memcpy(glyphs_.mapped(), atlas.data(), atlas.size() * sizeof(float));
  text_ = Buffer(device, sizeof(gpu::ComposeText), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, "compositor text");
  setText({});
}

void Compositor::setText(const std::vector<TextBox>& boxes) {
  auto* text = text_.as<gpu::ComposeText>();
  std::memset(text, 0, sizeof(gpu::ComposeText));
  uint32_t used = 0;
  for (const TextBox& box : boxes) {
    if (text->box_count == COMPOSE_MAX_BOXES) break;
    size_t columns = 0;
    for (const auto& line : box.lines) columns = std::max(columns, line.size());
    size_t rows = box.lines.size();
    if (columns == 0 || rows == 0) continue;
    rows = std::min(rows, (COMPOSE_MAX_CHARS - used) / columns);  // cut what does not fit
    if (rows == 0) break;
    gpu::ComposeTextBox& out = text->boxes[text->box_count++];
    out = {box.x, box.y, box.clip_x0, box.clip_x1, uint32_t(columns), uint32_t(rows), used, box.style};
    for (size_t r = 0; r < rows; ++r)
      for (size_t c = 0; c < columns; ++c)
        text->chars[used + r * columns + c] = c < box.lines[r].size() ? uint8_t(box.lines[r][c]) : ' ';
    used += uint32_t(rows * columns);
  }
}

void Compositor::resize(uint32_t width, uint32_t height) {
  if (width == width_ && height == height_) return;
  ImageDesc desc;
  desc.format = kFormat;
  desc.extent = {width, height, 1};
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  desc.name = "compositor custom slot";
  slots_[0] = Image(device_, desc);
  desc.name = "compositor hardware slot";
  slots_[1] = Image(device_, desc);
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  desc.name = "compositor output";
  output_ = Image(device_, desc);
  width_ = width;
  height_ = height;
}

void Compositor::prepare() {
  if (pipeline_) return;
  pipeline_ = &device_.pipelines().compute(shaders_, kShader);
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
  pipeline_->bind(cmd);
  VkDescriptorImageInfo custom{VK_NULL_HANDLE, slots_[0].view(), VK_IMAGE_LAYOUT_GENERAL};
  VkDescriptorImageInfo hardware{VK_NULL_HANDLE, slots_[1].view(), VK_IMAGE_LAYOUT_GENERAL};
  VkDescriptorImageInfo out{VK_NULL_HANDLE, output_.view(), VK_IMAGE_LAYOUT_GENERAL};
  VkDescriptorBufferInfo glyphs{glyphs_.handle(), 0, VK_WHOLE_SIZE};
  VkDescriptorBufferInfo text{text_.handle(), 0, VK_WHOLE_SIZE};
  pipeline_->pushDescriptors(cmd, {writeImage(COMPOSE_BINDING_CUSTOM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &custom),
                                   writeImage(COMPOSE_BINDING_HARDWARE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &hardware),
                                   writeImage(COMPOSE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &out),
                                   writeBuffer(COMPOSE_BINDING_GLYPHS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &glyphs),
                                   writeBuffer(COMPOSE_BINDING_TEXT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &text)});
  gpu::ComposePush push{mode, width_ / 2, gain, 0};
  pipeline_->pushConstants(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, groupCount(width_, COMPOSE_GROUP_SIZE), groupCount(height_, COMPOSE_GROUP_SIZE), 1);
  imageBarrier(cmd, {output_.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace tf
