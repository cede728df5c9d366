// Shader modules, push-descriptor set layouts, and compute/graphics pipeline creation.
// Variants of one shader are selected with specialization constants.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace tf {

class Device;

struct SpecConstant {
  uint32_t id = 0;
  uint32_t value = 0;  // ints, bools (0/1) and floats (bit-cast) are all 32-bit
};

struct DescriptorBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT;
};

struct PipelineLayoutDesc {
  std::vector<DescriptorBinding> bindings;  // set 0, written with vkCmdPushDescriptorSetKHR
  uint32_t push_constant_size = 0;
  VkShaderStageFlags push_constant_stages = VK_SHADER_STAGE_ALL;
};

struct VertexInputDesc {
  uint32_t stride = 0;
  std::vector<std::pair<VkFormat, uint32_t>> attributes;  // (format, offset), locations 0..n-1
};

struct GraphicsPipelineDesc {
  const std::vector<uint32_t>* vertex_spirv = nullptr;
  const std::vector<uint32_t>* fragment_spirv = nullptr;
  std::vector<SpecConstant> spec_constants;  // given to both stages
  VertexInputDesc vertex_input;
  VkFormat color_format = VK_FORMAT_R32G32B32A32_SFLOAT;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;  // VK_FORMAT_UNDEFINED: no depth
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
};

// A pipeline with its layout and push-descriptor set layout; destroys all three.
class Pipeline {
 public:
  Pipeline() = default;
  Pipeline(VkDevice device, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSetLayout set_layout,
           VkPipelineBindPoint bind_point)
      : device_(device), pipeline_(pipeline), layout_(layout), set_layout_(set_layout), bind_point_(bind_point) {}
  ~Pipeline();
  Pipeline(Pipeline&& other) noexcept;
  Pipeline& operator=(Pipeline&& other) noexcept;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkPipelineBindPoint bindPoint() const { return bind_point_; }
  explicit operator bool() const { return pipeline_ != VK_NULL_HANDLE; }

  void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, bind_point_, pipeline_); }
  void pushConstants(VkCommandBuffer cmd, const void* data, uint32_t size) const;
  void pushDescriptors(VkCommandBuffer cmd, const std::vector<VkWriteDescriptorSet>& writes) const;

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineBindPoint bind_point_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
  mutable PFN_vkCmdPushDescriptorSetKHR push_descriptor_ = nullptr;
};

Pipeline createComputePipeline(const Device& device, const std::vector<uint32_t>& spirv,
                               const PipelineLayoutDesc& layout, const std::vector<SpecConstant>& spec = {});
Pipeline createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc,
                                const PipelineLayoutDesc& layout);

// Helpers to fill VkWriteDescriptorSet for push descriptors. The info structs must outlive the
// push call.
VkWriteDescriptorSet writeImage(uint32_t binding, VkDescriptorType type, const VkDescriptorImageInfo* info);
VkWriteDescriptorSet writeBuffer(uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* info);

// Number of workgroups to cover `count` items with groups of `group`.
inline uint32_t groupCount(uint32_t count, uint32_t group) { return (count + group - 1) / group; }

}  // namespace tf
