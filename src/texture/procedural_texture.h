// Records the compute dispatch that generates a procedural texture into a texel buffer.
#pragma once

#include <vulkan/vulkan.h>

#include "scene/scene.h"
#include "shared_types.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

// The push constants procedural.comp reads for `desc`.
gpu::ProceduralPush proceduralPush(const TextureDesc& desc);

// Owns what the dispatch needs until the command buffer has run.
// The pipelines are the device's cached ones (vk/pipeline_cache.h).
struct ProceduralJob {
  const Pipeline* pipeline = nullptr;
  Buffer stops;
  const Pipeline* step_pipeline = nullptr;  // reaction_diffusion: the simulation step and its two state buffers
  Buffer state[2];
};

// Work a pattern needs before its dispatch is recorded: a reaction_diffusion simulation runs on
// the device here, in bounded submissions (throws StopRequested between them on a stop request).
void prepareProceduralTexture(const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                              ProceduralJob& job);

// Records the dispatch that fills `texels` (size >= texel count * bytes per texel); `job` is the
// one prepareProceduralTexture filled.
void recordProceduralTexture(VkCommandBuffer cmd, const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                             const Buffer& texels, ProceduralJob& job);

}  // namespace tf
