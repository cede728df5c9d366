// Compute-shader mip chains: one dispatch per level with push descriptors of two single-level
// UINT views (lavapipe cannot index an array of storage images at run time).
#include "texture/mip_chain.h"

#include <string>

#include "core/errors.h"
#include "mip_types.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/shader_library.h"

namespace tf {

VkFormat mipViewFormat(uint32_t encoding) {
  switch (encoding) {
    case TEXEL_RGBA8_UNORM:
    case TEXEL_RGBA8_SRGB: return VK_FORMAT_R8G8B8A8_UINT;
    case TEXEL_RGBA16_UNORM:
    case TEXEL_RGBA16F: return VK_FORMAT_R16G16B16A16_UINT;
    case TEXEL_RGBA32F: return VK_FORMAT_R32G32B32A32_UINT;
  }
  throw DeviceError("mip chain: unknown texel encoding " + std::to_string(encoding));
}

MipChainMemory mipChainMemory(VkExtent3D extent, uint32_t levels, TexelFormat format) {
  MipChainMemory memory;
  for (uint32_t l = 0; l < levels; ++l) {
    VkExtent3D e = mipExtent(extent, l);
    uint64_t bytes = uint64_t(e.width) * e.height * e.depth * bytesPerTexel(format);
    if (l == 0) memory.level0_bytes = bytes;
    memory.chain_bytes += bytes;
  }
  return memory;
}

const Pipeline& MipChainBuilder::pipelineFor(VkImageType type, uint32_t encoding) {
  auto key = std::make_pair(int(type), encoding);
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return it->second;
  const char* shader = type == VK_IMAGE_TYPE_1D   ? "texture/mip_downsample_1d.comp"
                       : type == VK_IMAGE_TYPE_3D ? "texture/mip_downsample_3d.comp"
                                                  : "texture/mip_downsample_2d.comp";
  PipelineLayoutDesc layout;
  layout.bindings = {{MIP_BINDING_SRC, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                     {MIP_BINDING_DST, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
  layout.push_constant_size = sizeof(gpu::MipPush);
  Pipeline pipeline =
      createComputePipeline(device_, shaders_.get(shader).spirv, layout, {{SPEC_MIP_ENCODING, encoding}});
  return pipelines_.emplace(key, std::move(pipeline)).first->second;
}

void MipChainBuilder::recordDispatches(VkCommandBuffer cmd, const Image& image, uint32_t encoding,
                                       uint32_t base_level, MipChainJob& job) {
  const ImageDesc& desc = image.desc();
  if (desc.mip_levels <= base_level + 1) return;
  if ((desc.flags & VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT) == 0 || (desc.usage & kMipChainImageUsage) != kMipChainImageUsage)
    throw DeviceError("mip chain: the image was not created with kMipChainImageFlags and kMipChainImageUsage");
  const VkFormat view_format = mipViewFormat(encoding);
  const Pipeline& pipeline = pipelineFor(desc.type, encoding);
  pipeline.bind(cmd);
  for (uint32_t level = base_level + 1; level < desc.mip_levels; ++level) {
    job.views.emplace_back(device_.device(),
                           image.createView(view_format, level - 1, 1, VK_IMAGE_USAGE_SAMPLED_BIT));
    VkImageView src = job.views.back().handle();
    job.views.emplace_back(device_.device(),
                           image.createView(view_format, level, 1, VK_IMAGE_USAGE_STORAGE_BIT));
    VkImageView dst = job.views.back().handle();
    VkDescriptorImageInfo src_info{VK_NULL_HANDLE, src, VK_IMAGE_LAYOUT_GENERAL};
    VkDescriptorImageInfo dst_info{VK_NULL_HANDLE, dst, VK_IMAGE_LAYOUT_GENERAL};
    pipeline.pushDescriptors(cmd, {writeImage(MIP_BINDING_SRC, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, &src_info),
                                   writeImage(MIP_BINDING_DST, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &dst_info)});
    VkExtent3D s = mipExtent(desc.extent, level - 1);
    VkExtent3D d = mipExtent(desc.extent, level);
    gpu::MipPush push{};
    push.src_size = {s.width, s.height, s.depth, 0};
    push.dst_size = {d.width, d.height, d.depth, 0};
    pipeline.pushConstants(cmd, &push, sizeof(push));
    if (desc.type == VK_IMAGE_TYPE_1D)
      vkCmdDispatch(cmd, groupCount(d.width, MIP_GROUP_SIZE_1D), 1, 1);
    else
      vkCmdDispatch(cmd, groupCount(d.width, MIP_GROUP_SIZE_2D), groupCount(d.height, MIP_GROUP_SIZE_2D), d.depth);
    // The level just written is the next dispatch's source.
    imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, level, 1});
  }
}

MipChainJob MipChainBuilder::record(VkCommandBuffer cmd, const Image& image, uint32_t encoding, uint32_t base_level) {
  const ImageDesc& desc = image.desc();
  MipChainJob job;
  imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, base_level + 1});
  if (desc.mip_levels > base_level + 1)
    imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, base_level + 1,
                       VK_REMAINING_MIP_LEVELS});
  recordDispatches(cmd, image, encoding, base_level, job);
  imageBarrier(cmd, {image.handle(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, VK_REMAINING_MIP_LEVELS});
  return job;
}

}  // namespace tf
