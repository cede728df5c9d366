// Texture creation: upload or generate level 0, then build the mip chain if the scene needs it.
#include "texture/gpu_texture.h"

#include <chrono>
#include <cstring>

#include "core/errors.h"
#include "texture/blit_mip_chain.h"
#include "texture/procedural_texture.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

VkImageType imageType(int dimension) {
  return dimension == 1 ? VK_IMAGE_TYPE_1D : dimension == 3 ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
}

uint64_t levelBytes(VkExtent3D extent, uint32_t levels, TexelFormat format) {
  uint64_t total = 0;
  for (uint32_t l = 0; l < levels; ++l) {
    VkExtent3D e = mipExtent(extent, l);
    total += uint64_t(e.width) * e.height * e.depth * bytesPerTexel(format);
  }
  return total;
}

}  // namespace

uint32_t maxTextureDimension(const Device& device, int dimension) {
  const VkPhysicalDeviceLimits& limits = device.properties().limits;
  if (dimension == 1) return limits.maxImageDimension1D;
  if (dimension == 3) return limits.maxImageDimension3D;
  return limits.maxImageDimension2D;
}

GpuTexture buildTexture(const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                        const TextureBuildOptions& options, const std::string& field,
                        std::vector<BuildRecord>* records) {
  GpuTexture texture;
  texture.name = desc.name;
  texture.dimension = desc.dimension;
  texture.color_space = desc.color_space;
  const uint32_t limit = maxTextureDimension(device, desc.dimension);

  TexelImage file_texels;
  if (desc.source == TextureSource::File) {
    file_texels = loadImageFile(desc.path, limit, field + ".path",
                                desc.format_given ? std::optional<TexelFormat>(desc.format) : std::nullopt);
    if (desc.dimension == 1 && file_texels.height != 1)
      throw InputError(desc.path.string() + ": " + field + ".dimension: a 1D texture file must be one row high, got " +
                       std::to_string(file_texels.height) + " rows");
    texture.format = file_texels.format;
    texture.extent = {file_texels.width, file_texels.height, 1};
  } else {
    texture.format = desc.format;
    texture.extent = {desc.size[0], desc.size[1], desc.size[2]};
    for (int axis = 0; axis < desc.dimension; ++axis)
      if (desc.size[axis] > limit)
        throw InputError(field + ".size[" + std::to_string(axis) + "]: " + std::to_string(desc.size[axis]) +
                         " texels is larger than the device limit of " + std::to_string(limit) + " for a " +
                         std::to_string(desc.dimension) + "D texture");
  }

  VkFormat format = vulkanFormat(texture.format, texture.color_space);
  VkFormatFeatureFlags2 needed = VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT |
                                 VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if (options.mip_chain) needed |= VK_FORMAT_FEATURE_2_BLIT_SRC_BIT | VK_FORMAT_FEATURE_2_BLIT_DST_BIT;
  if (!device.formatSupports(format, needed))
    throw DeviceError(device.name() + " cannot sample or build mips for texture '" + desc.name + "' in format " +
                      texelFormatName(texture.format));

  texture.levels = options.mip_chain ? fullMipLevelCount(texture.extent) : 1;
  ImageDesc image_desc;
  image_desc.type = imageType(desc.dimension);
  image_desc.format = format;
  image_desc.extent = texture.extent;
  image_desc.mip_levels = texture.levels;
  image_desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  texture.image = Image(device, image_desc);

  const uint64_t base_bytes = levelBytes(texture.extent, 1, texture.format);
  Buffer texels(device, base_bytes,
                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                desc.source == TextureSource::File);
  if (desc.source == TextureSource::File) std::memcpy(texels.mapped(), file_texels.bytes.data(), base_bytes);

  ProceduralJob job;
  double level0_ms = 0, mips_ms = 0;
  auto record_level0 = [&](VkCommandBuffer cmd) {
    if (desc.source == TextureSource::Procedural) {
      job = recordProceduralTexture(cmd, device, shaders, desc, texels);
      bufferBarrier(cmd, texels.handle(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    }
    imageBarrier(cmd, {texture.image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, 1});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = texture.extent;
    vkCmdCopyBufferToImage(cmd, texels.handle(), texture.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
  };
  if (!options.mip_chain) {
    level0_ms = 1e3 * device.submitAndWait([&](VkCommandBuffer cmd) {
      record_level0(cmd);
      imageBarrier(cmd, {texture.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, 1});
    });
  } else {
    level0_ms = 1e3 * device.submitAndWait(record_level0);
    mips_ms = 1e3 * device.submitAndWait([&](VkCommandBuffer cmd) {
      imageBarrier(cmd, {texture.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, 1});
      recordBlitMipChain(cmd, texture.image);
    });
  }
  if (records) {
    records->push_back({desc.name,
                        desc.source == TextureSource::File ? "texture (file upload)" : "texture (procedural, compute)",
                        base_bytes, level0_ms});
    if (options.mip_chain)
      records->push_back({desc.name, "mip chain (vkCmdBlitImage, " + std::to_string(texture.levels) + " levels)",
                          levelBytes(texture.extent, texture.levels, texture.format) - base_bytes, mips_ms});
  }
  return texture;
}

}  // namespace tf
