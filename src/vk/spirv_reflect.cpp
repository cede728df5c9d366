// SPIR-V reflection of descriptor bindings and push constant sizes (see spirv_reflect.h).
#include "vk/spirv_reflect.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "core/errors.h"

namespace tf {

namespace {

// The SPIR-V enumerants read here (SPIR-V specification, section 3).
enum : uint32_t {
  kMagic = 0x07230203,
  kOpEntryPoint = 15,
  kOpTypeBool = 20,
  kOpTypeInt = 21,
  kOpTypeFloat = 22,
  kOpTypeVector = 23,
  kOpTypeMatrix = 24,
  kOpTypeImage = 25,
  kOpTypeSampler = 26,
  kOpTypeSampledImage = 27,
  kOpTypeArray = 28,
  kOpTypeRuntimeArray = 29,
  kOpTypeStruct = 30,
  kOpTypePointer = 32,
  kOpConstant = 43,
  kOpSpecConstant = 50,
  kOpVariable = 59,
  kOpDecorate = 71,
  kOpMemberDecorate = 72,
  kDecorationBlock = 2,
  kDecorationBufferBlock = 3,
  kDecorationRowMajor = 4,
  kDecorationArrayStride = 6,
  kDecorationMatrixStride = 7,
  kDecorationBinding = 33,
  kDecorationDescriptorSet = 34,
  kDecorationOffset = 35,
  kStorageUniformConstant = 0,
  kStorageUniform = 2,
  kStoragePrivate = 6,
  kStorageFunction = 7,
  kStoragePushConstant = 9,
  kStorageStorageBuffer = 12,
  kStoragePhysicalStorageBuffer = 5349,
  kDimBuffer = 5,
  kDimSubpassData = 6,
};

struct Member {
  uint32_t offset = 0;
  uint32_t matrix_stride = 0;
  bool row_major = false;
};

struct Module {
  std::string shader;
  std::unordered_map<uint32_t, std::vector<uint32_t>> types;  // id -> the instruction's words
  std::unordered_map<uint32_t, uint32_t> constants;           // id -> value (low word)
  std::unordered_map<uint32_t, uint32_t> binding, set, array_stride;
  std::unordered_map<uint32_t, bool> block, buffer_block;
  std::unordered_map<uint32_t, std::map<uint32_t, Member>> members;  // struct id -> member index -> decorations
  std::vector<std::vector<uint32_t>> variables;
  VkShaderStageFlags stages = 0;

  [[noreturn]] void fail(const std::string& what) const { throw InputError("shader " + shader + ": " + what); }

  const std::vector<uint32_t>& type(uint32_t id) const {
    auto it = types.find(id);
    if (it == types.end()) fail("SPIR-V id " + std::to_string(id) + " is not a type");
    return it->second;
  }

  uint32_t constant(uint32_t id) const {
    auto it = constants.find(id);
    if (it == constants.end()) fail("an array length (SPIR-V id " + std::to_string(id) + ") is not a constant");
    return it->second;
  }

  // Bytes a value of `id` occupies in a block; `member` carries a matrix member's stride.
  uint32_t sizeOf(uint32_t id, const Member& member = {}) const {
    const auto& t = type(id);
    switch (t[0]) {
      case kOpTypeBool: return 4;
      case kOpTypeInt:
      case kOpTypeFloat: return t[2] / 8;
      case kOpTypeVector: return t[3] * sizeOf(t[2]);
      case kOpTypeMatrix: {
        uint32_t columns = t[3], rows = type(t[2])[3];
        uint32_t stride = member.matrix_stride ? member.matrix_stride : sizeOf(t[2]);
        return (member.row_major ? rows : columns) * stride;
      }
      case kOpTypeArray: {
        auto stride = array_stride.find(id);
        uint32_t element = stride != array_stride.end() ? stride->second : sizeOf(t[2], member);
        return constant(t[3]) * element;
      }
      case kOpTypeRuntimeArray: return 0;
      case kOpTypePointer: return 8;  // a buffer reference (PhysicalStorageBuffer64)
      case kOpTypeStruct: {
        uint32_t size = 0;
        auto decorations = members.find(id);
        for (uint32_t i = 2; i < t.size(); ++i) {
          Member m;
          if (decorations != members.end())
            if (auto it = decorations->second.find(i - 2); it != decorations->second.end()) m = it->second;
          size = std::max(size, m.offset + sizeOf(t[i], m));
        }
        return size;
      }
      default: fail("a block member has SPIR-V type opcode " + std::to_string(t[0]) + ", of no known size");
    }
  }

  // Bytes a variable of `id` holds as a value of its own (no block layout), saturating.
  uint64_t naturalSize(uint32_t id) const {
    constexpr uint64_t kSaturated = uint64_t(1) << 62;
    auto times = [&](uint64_t a, uint64_t b) { return (b != 0 && a > kSaturated / b) ? kSaturated : a * b; };
    const auto& t = type(id);
    switch (t[0]) {
      case kOpTypeBool: return 4;
      case kOpTypeInt:
      case kOpTypeFloat: return t[2] / 8;
      case kOpTypeVector:
      case kOpTypeMatrix: return times(t[3], naturalSize(t[2]));
      case kOpTypeArray: return times(constant(t[3]), naturalSize(t[2]));
      case kOpTypePointer: return 8;
      case kOpTypeStruct: {
        uint64_t size = 0;
        for (uint32_t i = 2; i < t.size(); ++i) size = std::min(kSaturated, size + naturalSize(t[i]));
        return size;
      }
      default: return 0;  // images, samplers: handles, not storage of the invocation's own
    }
  }

  VkDescriptorType descriptorType(uint32_t storage, uint32_t id) const {
    const auto& t = type(id);
    if (storage == kStorageUniform && t[0] == kOpTypeStruct)
      return buffer_block.count(id) ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    if (storage == kStorageStorageBuffer && t[0] == kOpTypeStruct) return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    if (storage == kStorageUniformConstant) {
      if (t[0] == kOpTypeSampler) return VK_DESCRIPTOR_TYPE_SAMPLER;
      if (t[0] == kOpTypeSampledImage) {
        return type(t[2])[3] == kDimBuffer ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER
                                           : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      }
      if (t[0] == kOpTypeImage) {
        uint32_t dim = t[3], sampled = t[7];
        if (dim == kDimSubpassData) return VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT;
        if (dim == kDimBuffer)
          return sampled == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
        return sampled == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
      }
    }
    fail("a descriptor has SPIR-V type opcode " + std::to_string(t[0]) + " in storage class " +
         std::to_string(storage) + ", which has no descriptor type here");
  }
};

VkShaderStageFlags stageOf(uint32_t execution_model) {
  switch (execution_model) {
    case 0: return VK_SHADER_STAGE_VERTEX_BIT;
    case 1: return VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT;
    case 2: return VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;
    case 3: return VK_SHADER_STAGE_GEOMETRY_BIT;
    case 4: return VK_SHADER_STAGE_FRAGMENT_BIT;
    case 5: return VK_SHADER_STAGE_COMPUTE_BIT;
    default: return 0;
  }
}

Module parse(const std::vector<uint32_t>& words, const std::string& shader) {
  Module m;
  m.shader = shader;
  if (words.size() < 5 || words[0] != kMagic) m.fail("not a SPIR-V module (no magic number)");
  for (size_t pos = 5; pos < words.size();) {
    const uint32_t count = words[pos] >> 16, op = words[pos] & 0xffff;
    if (count == 0 || pos + count > words.size()) m.fail("truncated SPIR-V instruction at word " + std::to_string(pos));
    std::vector<uint32_t> in(words.begin() + pos, words.begin() + pos + count);
    in[0] = op;
    pos += count;
    switch (op) {
      case kOpEntryPoint:
        if (count > 1) m.stages |= stageOf(in[1]);
        break;
      case kOpTypeBool:
      case kOpTypeInt:
      case kOpTypeFloat:
      case kOpTypeVector:
      case kOpTypeMatrix:
      case kOpTypeImage:
      case kOpTypeSampler:
      case kOpTypeSampledImage:
      case kOpTypeArray:
      case kOpTypeRuntimeArray:
      case kOpTypeStruct:
      case kOpTypePointer:
        if (count > 1) m.types[in[1]] = std::move(in);
        break;
      case kOpConstant:
      case kOpSpecConstant:  // an array sized by a specialization constant: its default
        if (count > 3) m.constants[in[2]] = in[3];
        break;
      case kOpVariable:
        if (count > 3) m.variables.push_back(std::move(in));
        break;
      case kOpDecorate:
        if (count < 3) break;
        if (in[2] == kDecorationBlock) m.block[in[1]] = true;
        if (in[2] == kDecorationBufferBlock) m.buffer_block[in[1]] = true;
        if (count > 3 && in[2] == kDecorationBinding) m.binding[in[1]] = in[3];
        if (count > 3 && in[2] == kDecorationDescriptorSet) m.set[in[1]] = in[3];
        if (count > 3 && in[2] == kDecorationArrayStride) m.array_stride[in[1]] = in[3];
        break;
      case kOpMemberDecorate: {
        if (count < 4) break;
        Member& member = m.members[in[1]][in[2]];
        if (count > 4 && in[3] == kDecorationOffset) member.offset = in[4];
        if (count > 4 && in[3] == kDecorationMatrixStride) member.matrix_stride = in[4];
        if (in[3] == kDecorationRowMajor) member.row_major = true;
        break;
      }
      default: break;
    }
  }
  if (!m.stages) m.fail("the SPIR-V module has no entry point of a known stage");
  return m;
}

}  // namespace

bool declaresBufferReference(const std::vector<uint32_t>& spirv, const std::string& shader) {
  const Module m = parse(spirv, shader);
  return std::any_of(m.types.begin(), m.types.end(), [](const auto& type) {
    const std::vector<uint32_t>& t = type.second;
    return t[0] == kOpTypePointer && t.size() > 2 && t[2] == kStoragePhysicalStorageBuffer;
  });
}

uint64_t privateVariableBytes(const std::vector<uint32_t>& spirv, const std::string& shader) {
  const Module m = parse(spirv, shader);
  uint64_t bytes = 0;
  for (const auto& var : m.variables) {
    if (var[3] != kStorageFunction && var[3] != kStoragePrivate) continue;
    const auto& pointer = m.type(var[1]);
    if (pointer[0] != kOpTypePointer) m.fail("OpVariable " + std::to_string(var[2]) + " is not of a pointer type");
    bytes = std::min(uint64_t(1) << 62, bytes + m.naturalSize(pointer[3]));
  }
  return bytes;
}

PipelineLayoutDesc reflectLayout(const std::vector<uint32_t>& spirv, const std::string& shader) {
  const Module m = parse(spirv, shader);
  PipelineLayoutDesc layout;
  for (const auto& var : m.variables) {
    const uint32_t id = var[2], storage = var[3];
    const auto& pointer = m.type(var[1]);
    if (pointer[0] != kOpTypePointer) m.fail("OpVariable " + std::to_string(id) + " is not of a pointer type");
    const uint32_t pointee = pointer[3];
    if (storage == kStoragePushConstant) {
      layout.push_constant_size = std::max(layout.push_constant_size, m.sizeOf(pointee));
      layout.push_constant_stages = m.stages;
      continue;
    }
    if (storage != kStorageUniformConstant && storage != kStorageUniform && storage != kStorageStorageBuffer) continue;
    auto binding = m.binding.find(id);
    if (binding == m.binding.end()) m.fail("a resource (SPIR-V id " + std::to_string(id) + ") has no binding");
    auto set = m.set.find(id);
    if (set != m.set.end() && set->second != 0)
      m.fail("binding " + std::to_string(binding->second) + " is in descriptor set " + std::to_string(set->second) +
             "; only set 0 is pushed");
    DescriptorBinding b;
    b.binding = binding->second;
    b.stages = m.stages;
    uint32_t element = pointee;
    const auto& t = m.type(pointee);
    if (t[0] == kOpTypeArray) {
      b.count = m.constant(t[3]);
      element = t[2];
    } else if (t[0] == kOpTypeRuntimeArray) {
      m.fail("binding " + std::to_string(b.binding) + " is a runtime-sized array of descriptors");
    }
    b.type = m.descriptorType(storage, element);
    for (const auto& other : layout.bindings)
      if (other.binding == b.binding) m.fail("binding " + std::to_string(b.binding) + " is declared twice");
    layout.bindings.push_back(b);
  }
  std::sort(layout.bindings.begin(), layout.bindings.end(),
            [](const DescriptorBinding& x, const DescriptorBinding& y) { return x.binding < y.binding; });
  return layout;
}

PipelineLayoutDesc mergeLayouts(const PipelineLayoutDesc& a, const PipelineLayoutDesc& b, const std::string& pipeline) {
  PipelineLayoutDesc merged = a;
  for (const auto& binding : b.bindings) {
    auto it = std::find_if(merged.bindings.begin(), merged.bindings.end(),
                           [&](const DescriptorBinding& x) { return x.binding == binding.binding; });
    if (it == merged.bindings.end()) {
      merged.bindings.push_back(binding);
      continue;
    }
    if (it->type != binding.type || it->count != binding.count)
      throw InputError("pipeline " + pipeline + ": binding " + std::to_string(binding.binding) +
                       " is declared with different descriptor types or counts in its stages");
    it->stages |= binding.stages;
  }
  std::sort(merged.bindings.begin(), merged.bindings.end(),
            [](const DescriptorBinding& x, const DescriptorBinding& y) { return x.binding < y.binding; });
  merged.push_constant_size = std::max(a.push_constant_size, b.push_constant_size);
  merged.push_constant_stages = a.push_constant_stages | b.push_constant_stages;
  return merged;
}

}  // namespace tf
