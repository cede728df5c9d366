// The device's one cache of compute and graphics pipelines, keyed by what makes two pipelines
// differ (PipelineKey: the shader library, shader names, specialization constants and, for
// graphics, vertex input, attachment formats and culling). Each entry remembers its shaders'
// generations in the library; after hot reload replaces a shader's SPIR-V (bumping its
// generation), the next lookup of a pipeline using that shader rebuilds it, and only it
// (Granite's lazy model). A rebuild destroys the old pipeline at once: the caller must have none
// of its commands in flight (hot reload waits for the device to be idle before using the cache).
// Entries live as long as the device (Device::pipelines()), whatever library built them.
#pragma once

#include <compare>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "vk/pipelines.h"

namespace tf {

class Device;
class ShaderLibrary;

struct PipelineKey {
  uint64_t library = 0;              // ShaderLibrary::id()
  std::vector<std::string> shaders;  // compute: {shader}; graphics: {vertex, fragment}
  std::vector<SpecConstant> spec;
  bool graphics = false;
  VertexInputDesc vertex_input;  // graphics only, as are the three below
  VkFormat color_format = VK_FORMAT_UNDEFINED;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkCullModeFlags cull_mode = 0;
  auto operator<=>(const PipelineKey&) const = default;
};

class PipelineCache {
 public:
  // One cached pipeline; its address is stable for the cache's life (a rebuild replaces the
  // pipeline inside it), so a caller may keep the pointer as a handle for get().
  struct Entry {
    PipelineKey key;
    Pipeline pipeline;
    std::vector<uint64_t> generations;  // of key.shaders, when the pipeline was built
    uint64_t epoch = 0;                 // the library's epoch when the generations were last checked
  };

  explicit PipelineCache(const Device& device) : device_(device) {}

  // The pipeline of `shader` (its path in `shaders`) with `spec`, built on first use or when the
  // shader's generation changed since.
  const Pipeline& compute(ShaderLibrary& shaders, const std::string& shader,
                          const std::vector<SpecConstant>& spec = {});
  // The same for a graphics pipeline; desc's shader names are looked up in `shaders` (its SPIR-V
  // pointers are ignored).
  const Pipeline& graphics(ShaderLibrary& shaders, const GraphicsPipelineDesc& desc);

  // The entry of a key, built or rebuilt as above; get() revalidates a kept entry cheaply.
  Entry& entry(ShaderLibrary& shaders, const PipelineKey& key);
  const Pipeline& get(ShaderLibrary& shaders, Entry& entry);

  // Pipelines created so far (first builds and rebuilds).
  uint64_t creations() const { return creations_; }
  size_t size() const { return entries_.size(); }

 private:
  void build(ShaderLibrary& shaders, Entry& entry);

  const Device& device_;
  std::map<PipelineKey, Entry> entries_;
  uint64_t creations_ = 0;
  std::recursive_mutex mutex_;
};

// The key of a graphics pipeline described by `desc` (its shader names, not its SPIR-V pointers).
PipelineKey graphicsKey(const ShaderLibrary& shaders, const GraphicsPipelineDesc& desc);

}  // namespace tf
