// Pipeline creation with reflected layouts and specialization constants; descriptors pushed or
// written into per-command-buffer sets.
#include "vk/pipelines.h"

#include <utility>

#include "core/errors.h"
#include "vk/descriptor_arena.h"
#include "vk/device.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

struct ShaderModule {
  VkDevice device;
  VkShaderModule module = VK_NULL_HANDLE;
  ShaderModule(VkDevice d, const std::vector<uint32_t>& spirv) : device(d) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size() * sizeof(uint32_t);
    info.pCode = spirv.data();
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  }
  ~ShaderModule() { vkDestroyShaderModule(device, module, nullptr); }
};

struct SpecInfo {
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<uint32_t> data;
  VkSpecializationInfo info{};
  explicit SpecInfo(const std::vector<SpecConstant>& constants) {
    for (size_t i = 0; i < constants.size(); ++i) {
      entries.push_back({constants[i].id, static_cast<uint32_t>(i * 4), 4});
      data.push_back(constants[i].value);
    }
    info.mapEntryCount = static_cast<uint32_t>(entries.size());
    info.pMapEntries = entries.data();
    info.dataSize = data.size() * 4;
    info.pData = data.data();
  }
};

std::pair<VkDescriptorSetLayout, VkPipelineLayout> createLayouts(const Device& owner, const PipelineLayoutDesc& desc) {
  VkDevice device = owner.device();
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (const auto& b : desc.bindings) bindings.push_back({b.binding, b.type, b.count, b.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  if (owner.capabilities().push_descriptors) set_info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  set_info.bindingCount = static_cast<uint32_t>(bindings.size());
  set_info.pBindings = bindings.data();
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout));

  VkPushConstantRange range{desc.push_constant_stages, 0, desc.push_constant_size};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = desc.push_constant_size ? 1 : 0;
  layout_info.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkResult result = vkCreatePipelineLayout(device, &layout_info, nullptr, &layout);
  if (result != VK_SUCCESS) {
    vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
    VK_CHECK(result);
  }
  return {set_layout, layout};
}

// Destroys the layouts if pipeline creation throws; dismissed once a Pipeline owns them.
struct LayoutGuard {
  VkDevice device;
  VkDescriptorSetLayout set_layout;
  VkPipelineLayout layout;
  bool dismissed = false;
  ~LayoutGuard() {
    if (dismissed) return;
    vkDestroyPipelineLayout(device, layout, nullptr);
    vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
  }
};

// Names the pipeline and its layout after its shaders, for validation messages.
void nameObjects(const Device& device, VkPipeline pipeline, VkPipelineLayout layout, const std::string& shaders) {
  device.setObjectName(VK_OBJECT_TYPE_PIPELINE, pipeline, "pipeline " + shaders);
  device.setObjectName(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, "layout of " + shaders);
}

}  // namespace

Pipeline::~Pipeline() { release(); }

void Pipeline::release() {
  if (!device_) return;
  if (pipeline_) vkDestroyPipeline(device_, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
  if (set_layout_) vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  set_layout_ = VK_NULL_HANDLE;
}

Pipeline::Pipeline(Pipeline&& other) noexcept { *this = std::move(other); }

Pipeline& Pipeline::operator=(Pipeline&& other) noexcept {
  if (this != &other) {
    release();
    owner_ = std::exchange(other.owner_, nullptr);
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    pipeline_ = std::exchange(other.pipeline_, VK_NULL_HANDLE);
    layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
    set_layout_ = std::exchange(other.set_layout_, VK_NULL_HANDLE);
    bind_point_ = other.bind_point_;
    layout_desc_ = std::move(other.layout_desc_);
    push_descriptor_ = std::exchange(other.push_descriptor_, nullptr);
  }
  return *this;
}

void Pipeline::pushConstants(VkCommandBuffer cmd, const void* data, uint32_t size) const {
  vkCmdPushConstants(cmd, layout_, layout_desc_.push_constant_stages, 0, size, data);
}

void Pipeline::pushDescriptors(VkCommandBuffer cmd, const std::vector<VkWriteDescriptorSet>& writes) const {
  if (!owner_->capabilities().push_descriptors) {
    VkDescriptorSet set = owner_->descriptorArena().allocate(cmd, set_layout_);
    std::vector<VkWriteDescriptorSet> to_set = writes;
    for (auto& write : to_set) write.dstSet = set;
    vkUpdateDescriptorSets(device_, static_cast<uint32_t>(to_set.size()), to_set.data(), 0, nullptr);
    vkCmdBindDescriptorSets(cmd, bind_point_, layout_, 0, 1, &set, 0, nullptr);
    return;
  }
  if (!push_descriptor_) {
    push_descriptor_ =
        reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
    if (!push_descriptor_) throw DeviceError("vkCmdPushDescriptorSetKHR is not available (VK_KHR_push_descriptor)");
  }
  push_descriptor_(cmd, bind_point_, layout_, 0, static_cast<uint32_t>(writes.size()), writes.data());
}

Pipeline createComputePipeline(const Device& device, const std::vector<uint32_t>& spirv, const std::string& name,
                               const std::vector<SpecConstant>& spec) {
  VkDevice vk = device.device();
  PipelineLayoutDesc layout_desc = reflectLayout(spirv, name);
  auto [set_layout, layout] = createLayouts(device, layout_desc);
  LayoutGuard guard{vk, set_layout, layout};
  ShaderModule module(vk, spirv);
  SpecInfo spec_info(spec);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module.module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = &spec_info.info;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(vk, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  guard.dismissed = true;
  nameObjects(device, pipeline, layout, name);
  return Pipeline(device, vk, pipeline, layout, set_layout, VK_PIPELINE_BIND_POINT_COMPUTE, std::move(layout_desc));
}

Pipeline createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc) {
  VkDevice vk = device.device();
  PipelineLayoutDesc layout_desc = mergeLayouts(reflectLayout(*desc.vertex_spirv, desc.vertex_name),
                                                reflectLayout(*desc.fragment_spirv, desc.fragment_name),
                                                desc.vertex_name + " + " + desc.fragment_name);
  auto [set_layout, layout] = createLayouts(device, layout_desc);
  LayoutGuard guard{vk, set_layout, layout};
  ShaderModule vert(vk, *desc.vertex_spirv);
  ShaderModule frag(vk, *desc.fragment_spirv);
  SpecInfo spec_info(desc.spec_constants);

  VkPipelineShaderStageCreateInfo stages[2]{};
  for (int i = 0; i < 2; ++i) {
    stages[i].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[i].pName = "main";
    stages[i].pSpecializationInfo = &spec_info.info;
  }
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vert.module;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = frag.module;

  VkVertexInputBindingDescription binding{0, desc.vertex_input.stride, VK_VERTEX_INPUT_RATE_VERTEX};
  std::vector<VkVertexInputAttributeDescription> attributes;
  for (uint32_t i = 0; i < desc.vertex_input.attributes.size(); ++i)
    attributes.push_back({i, 0, desc.vertex_input.attributes[i].first, desc.vertex_input.attributes[i].second});
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  if (desc.vertex_input.stride) {
    vertex_input.vertexBindingDescriptionCount = 1;
    vertex_input.pVertexBindingDescriptions = &binding;
    vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
    vertex_input.pVertexAttributeDescriptions = attributes.data();
  }
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cull_mode;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  bool has_depth = desc.depth_format != VK_FORMAT_UNDEFINED;
  depth.depthTestEnable = has_depth;
  depth.depthWriteEnable = has_depth;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &blend_attachment;
  VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &desc.color_format;
  rendering.depthAttachmentFormat = desc.depth_format;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(vk, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  guard.dismissed = true;
  nameObjects(device, pipeline, layout, desc.vertex_name + " + " + desc.fragment_name);
  return Pipeline(device, vk, pipeline, layout, set_layout, VK_PIPELINE_BIND_POINT_GRAPHICS, std::move(layout_desc));
}

VkWriteDescriptorSet writeImage(uint32_t binding, VkDescriptorType type, const VkDescriptorImageInfo* info) {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pImageInfo = info;
  return w;
}

VkWriteDescriptorSet writeBuffer(uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* info) {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pBufferInfo = info;
  return w;
}

}  // namespace tf
