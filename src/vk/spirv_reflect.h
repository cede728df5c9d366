// Pipeline layouts read from SPIR-V: the descriptor bindings (set 0, pushed with
// vkCmdPushDescriptorSetKHR) and the push constant block size each shader declares, so no caller
// writes a layout by hand. Walks the module's words; glslang's AST is not needed.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace tf {

struct DescriptorBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT;
  uint32_t count = 1;  // an array of descriptors: its length
  bool operator==(const DescriptorBinding&) const = default;
};

struct PipelineLayoutDesc {
  std::vector<DescriptorBinding> bindings;  // set 0, sorted by binding
  uint32_t push_constant_size = 0;
  VkShaderStageFlags push_constant_stages = 0;  // the stages that declare the push constant block
  bool operator==(const PipelineLayoutDesc&) const = default;
};

// The layout one shader module declares; its stage comes from its entry point. Throws
// InputError naming `shader` for a module that is not SPIR-V, uses a descriptor set other than 0,
// or declares a resource this project cannot push (e.g. an acceleration structure).
PipelineLayoutDesc reflectLayout(const std::vector<uint32_t>& spirv, const std::string& shader);

// Whether the module declares a pointer into physical storage buffer memory: a buffer reference
// (GL_EXT_buffer_reference), made from a 64-bit address the shader holds. Throws InputError
// naming `shader` for a module that is not SPIR-V.
bool declaresBufferReference(const std::vector<uint32_t>& spirv, const std::string& shader);

// Bytes of the module's Function and Private variables (locals and globals without storage), at
// their natural sizes (arrays whole, structs as the sum of their members), saturating at 2^62:
// what every invocation holds for itself. Throws InputError naming `shader` for a module that is
// not SPIR-V.
uint64_t privateVariableBytes(const std::vector<uint32_t>& spirv, const std::string& shader);

// The layout of a pipeline made of both stages: bindings used by both get both stage bits; a
// binding declared with two different types throws InputError naming `pipeline`.
PipelineLayoutDesc mergeLayouts(const PipelineLayoutDesc& a, const PipelineLayoutDesc& b, const std::string& pipeline);

}  // namespace tf
