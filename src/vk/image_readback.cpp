// Image level or buffer -> host bytes through a host-visible buffer.
#include "vk/image_readback.h"

#include <cstring>

#include "vk/device.h"
#include "vk/resources.h"

namespace tf {

std::vector<uint8_t> readImageLevel(const Device& device, const Image& image, uint32_t level, uint32_t bytes_per_texel,
                                    VkImageLayout layout) {
  VkExtent3D extent = mipExtent(image.desc().extent, level);
  VkDeviceSize size = VkDeviceSize(extent.width) * extent.height * extent.depth * bytes_per_texel;
  Buffer staging(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                 "readback of " + (image.desc().name.empty() ? std::string("an image") : image.desc().name));
  device.submitAndWait([&](VkCommandBuffer cmd) {
    imageBarrier(cmd, {image.handle(), layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT, level, 1, image.desc().aspect});
    VkBufferImageCopy region{};
    region.imageSubresource = {image.desc().aspect, level, 0, 1};
    region.imageExtent = extent;
    vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1, &region);
    imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout, VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT,
                       level, 1, image.desc().aspect});
    bufferBarrier(cmd, staging.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  std::vector<uint8_t> bytes(size);
  std::memcpy(bytes.data(), staging.mapped(), size);
  return bytes;
}

std::vector<uint8_t> readBufferBytes(const Device& device, const Buffer& buffer) {
  const VkDeviceSize size = buffer.size();
  Buffer staging(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "readback of a buffer");
  device.submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, buffer.handle(), staging.handle(), 1, &region);
    bufferBarrier(cmd, staging.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  std::vector<uint8_t> bytes(size);
  std::memcpy(bytes.data(), staging.mapped(), size);
  return bytes;
}

}  // namespace tf
