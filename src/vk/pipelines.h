// Shader modules, descriptor set layouts, and compute/graphics pipeline creation. Each
// pipeline's layout is reflected from its shaders' SPIR-V (vk/spirv_reflect.h). Variants of one
// shader are selected with specialization constants. Descriptors are pushed
// (VK_KHR_push_descriptor) where the device has push descriptors, else written into a set of the
// device's DescriptorArena and bound: one call, pushDescriptors, for every caller.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vk/spirv_reflect.h"

namespace tf {

class Device;

struct SpecConstant {
  uint32_t id = 0;
  uint32_t value = 0;  // ints, bools (0/1) and floats (bit-cast) are all 32-bit
  auto operator<=>(const SpecConstant&) const = default;
};

struct VertexInputDesc {
  uint32_t stride = 0;
  std::vector<std::pair<VkFormat, uint32_t>> attributes;  // (format, offset), locations 0..n-1
  auto operator<=>(const VertexInputDesc&) const = default;
};

struct GraphicsPipelineDesc {
  const std::vector<uint32_t>* vertex_spirv = nullptr;
  const std::vector<uint32_t>* fragment_spirv = nullptr;
  std::string vertex_name = "vertex shader", fragment_name = "fragment shader";  // for messages
  std::vector<SpecConstant> spec_constants;                                      // given to both stages
  VertexInputDesc vertex_input;
  VkFormat color_format = VK_FORMAT_R32G32B32A32_SFLOAT;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;  // VK_FORMAT_UNDEFINED: no depth
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
};

// A pipeline with its layout and set layout; destroys all three.
class Pipeline {
 public:
  Pipeline() = default;
  Pipeline(const Device& owner, VkDevice device, VkPipeline pipeline, VkPipelineLayout layout,
           VkDescriptorSetLayout set_layout, VkPipelineBindPoint bind_point, PipelineLayoutDesc layout_desc)
      : owner_(&owner),
        device_(device),
        pipeline_(pipeline),
        layout_(layout),
        set_layout_(set_layout),
        bind_point_(bind_point),
        layout_desc_(std::move(layout_desc)) {}
  ~Pipeline();
  Pipeline(Pipeline&& other) noexcept;
  Pipeline& operator=(Pipeline&& other) noexcept;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  explicit operator bool() const { return pipeline_ != VK_NULL_HANDLE; }

  void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, bind_point_, pipeline_); }
  void pushConstants(VkCommandBuffer cmd, const void* data, uint32_t size) const;
  // Binds `writes` (dstSet left 0) as set 0 for the draws and dispatches that follow. Without push
  // descriptors the set lives until the command buffer's sets are released (Device::submitAndWait
  // does it; a caller with its own command buffer calls DescriptorArena::releaseSets after its
  // fence).
  void pushDescriptors(VkCommandBuffer cmd, const std::vector<VkWriteDescriptorSet>& writes) const;

 private:
  void release();
  const Device* owner_ = nullptr;
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineBindPoint bind_point_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
  PipelineLayoutDesc layout_desc_;
  mutable PFN_vkCmdPushDescriptorSetKHR push_descriptor_ = nullptr;
};

// `name` (the shader's path) names the shader in reflection errors.
Pipeline createComputePipeline(const Device& device, const std::vector<uint32_t>& spirv, const std::string& name,
                               const std::vector<SpecConstant>& spec = {});
Pipeline createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc);

// Helpers to fill VkWriteDescriptorSet for pushDescriptors. The info structs must outlive the
// call.
VkWriteDescriptorSet writeImage(uint32_t binding, VkDescriptorType type, const VkDescriptorImageInfo* info);
VkWriteDescriptorSet writeBuffer(uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* info);

// Number of workgroups to cover `count` items with groups of `group`.
inline uint32_t groupCount(uint32_t count, uint32_t group) { return (count + group - 1) / group; }

}  // namespace tf
