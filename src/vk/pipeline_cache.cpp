// Pipelines by key, rebuilt lazily when a shader's generation changes (see pipeline_cache.h).
#include "vk/pipeline_cache.h"

#include "vk/shader_library.h"

namespace tf {

PipelineKey graphicsKey(const ShaderLibrary& shaders, const GraphicsPipelineDesc& desc) {
  PipelineKey key;
  key.library = shaders.id();
  key.shaders = {desc.vertex_name, desc.fragment_name};
  key.spec = desc.spec_constants;
  key.graphics = true;
  key.vertex_input = desc.vertex_input;
  key.color_format = desc.color_format;
  key.depth_format = desc.depth_format;
  key.cull_mode = desc.cull_mode;
  return key;
}

const Pipeline& PipelineCache::compute(ShaderLibrary& shaders, const std::string& shader,
                                       const std::vector<SpecConstant>& spec) {
  PipelineKey key;
  key.library = shaders.id();
  key.shaders = {shader};
  key.spec = spec;
  return get(shaders, entry(shaders, key));
}

const Pipeline& PipelineCache::graphics(ShaderLibrary& shaders, const GraphicsPipelineDesc& desc) {
  return get(shaders, entry(shaders, graphicsKey(shaders, desc)));
}

PipelineCache::Entry& PipelineCache::entry(ShaderLibrary& shaders, const PipelineKey& key) {
  std::lock_guard lock(mutex_);
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    Entry fresh;
    fresh.key = key;
    build(shaders, fresh);  // throws (a shader that does not compile) before anything is cached
    it = entries_.emplace(key, std::move(fresh)).first;
  }
  return it->second;
}

const Pipeline& PipelineCache::get(ShaderLibrary& shaders, Entry& entry) {
  std::lock_guard lock(mutex_);
  if (entry.epoch == shaders.epoch()) return entry.pipeline;
  for (size_t i = 0; i < entry.key.shaders.size(); ++i)
    if (shaders.generation(entry.key.shaders[i]) != entry.generations[i]) {
      build(shaders, entry);  // on a throw the entry keeps its last pipeline and is checked again next time
      return entry.pipeline;
    }
  entry.epoch = shaders.epoch();
  return entry.pipeline;
}

void PipelineCache::build(ShaderLibrary& shaders, Entry& entry) {
  const PipelineKey& key = entry.key;
  // The generations before get(): a get() that compiles a dropped shader does not bump it again.
  std::vector<uint64_t> generations;
  for (const auto& name : key.shaders) generations.push_back(shaders.generation(name));
  const uint64_t epoch = shaders.epoch();
  if (key.graphics) {
    GraphicsPipelineDesc desc;
    desc.vertex_name = key.shaders[0];
    desc.fragment_name = key.shaders[1];
    desc.vertex_spirv = &shaders.get(key.shaders[0]).spirv;
    desc.fragment_spirv = &shaders.get(key.shaders[1]).spirv;
    desc.spec_constants = key.spec;
    desc.vertex_input = key.vertex_input;
    desc.color_format = key.color_format;
    desc.depth_format = key.depth_format;
    desc.cull_mode = key.cull_mode;
    entry.pipeline = createGraphicsPipeline(device_, desc);
  } else {
    entry.pipeline = createComputePipeline(device_, shaders.get(key.shaders[0]).spirv, key.shaders[0], key.spec);
  }
  entry.generations = std::move(generations);
  entry.epoch = epoch;
  ++creations_;
}

}  // namespace tf
