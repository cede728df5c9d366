// Procedural texture generation on the device (shaders/texture/procedural.comp).
#include "texture/procedural_texture.h"

#include <algorithm>

#include "texture/reaction_diffusion.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/pipeline_cache.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

uint32_t patternId(ProceduralPattern pattern) {
  switch (pattern) {
    case ProceduralPattern::Checkerboard: return PATTERN_CHECKERBOARD;
    case ProceduralPattern::GridLines: return PATTERN_GRID;
    case ProceduralPattern::ZonePlate: return PATTERN_ZONE_PLATE;
    case ProceduralPattern::ValueNoise: return PATTERN_NOISE;
    case ProceduralPattern::Ramp: return PATTERN_RAMP;
    case ProceduralPattern::ReactionDiffusion: break;  // its own shaders
  }
  return PATTERN_CHECKERBOARD;
}

}  // namespace

gpu::ProceduralPush proceduralPush(const TextureDesc& desc) {
  const ProceduralDesc& p = desc.procedural;
  gpu::ProceduralPush push{};
  push.size = {desc.size[0], desc.size[1], desc.size[2], uint32_t(desc.dimension)};
  push.pattern = {patternId(p.pattern), uint32_t(std::max(p.cells, 1)), uint32_t(std::max(p.octaves, 1)), p.seed};
  push.encoding = {uint32_t(texelEncoding(desc.format, desc.color_space)),
                   uint32_t(std::min<size_t>(p.stops.size(), PROCEDURAL_MAX_STOPS)), 0, 0};
  push.params = {p.line_width, p.frequency, 0, 0};
  push.color_a = p.color_a;
  push.color_b = p.color_b;
  return push;
}

void prepareProceduralTexture(const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                              ProceduralJob& job) {
  if (desc.procedural.pattern == ProceduralPattern::ReactionDiffusion)
    simulateReactionDiffusion(device, shaders, desc, job);
}

void recordProceduralTexture(VkCommandBuffer cmd, const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                             const Buffer& texels, ProceduralJob& job) {
  if (desc.procedural.pattern == ProceduralPattern::ReactionDiffusion) {
    recordReactionDiffusionColor(cmd, desc, texels, job);
    return;
  }
  job.pipeline = &device.pipelines().compute(shaders, "texture/procedural.comp");

  job.stops = Buffer(device, sizeof(gpu::RampStopGpu) * PROCEDURAL_MAX_STOPS, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true,
                     "ramp stops of texture '" + desc.name + "'");
  auto* stops = job.stops.as<gpu::RampStopGpu>();
  const auto& src = desc.procedural.stops;
  for (size_t i = 0; i < PROCEDURAL_MAX_STOPS; ++i) {
    stops[i] = {};
    if (i < src.size()) stops[i] = {src[i].color, glm::vec4(src[i].position, 0, 0, 0)};
  }

  gpu::ProceduralPush push = proceduralPush(desc);
  VkDescriptorBufferInfo texel_info{texels.handle(), 0, VK_WHOLE_SIZE};
  VkDescriptorBufferInfo stop_info{job.stops.handle(), 0, VK_WHOLE_SIZE};
  job.pipeline->bind(cmd);
  job.pipeline->pushDescriptors(cmd, {writeBuffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &texel_info),
                                      writeBuffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &stop_info)});
  job.pipeline->pushConstants(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, groupCount(desc.size[0], PROCEDURAL_GROUP_SIZE), groupCount(desc.size[1], PROCEDURAL_GROUP_SIZE),
                desc.size[2]);
}

}  // namespace tf
