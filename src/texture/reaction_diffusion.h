// The `reaction_diffusion` procedural pattern: a Gray-Scott system whose initial state is made
// on the host, stepped on the device by shaders/texture/reaction_diffusion_step.comp (one
// dispatch per step, two state buffers used in turn) and turned into texels by
// reaction_diffusion_color.comp; the texture is then mip-mapped and filtered like any other.
// The CPU twin (same formulas in float) is here too, for the tests.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

#include "reaction_diffusion_types.h"
#include "scene/scene.h"
#include "texture/procedural_texture.h"

namespace tf {

// (u, v) per texel, x fastest: u = 1, v = 0 but in the seeded discs, where u = 0.5, v = 0.25.
// Discs wrap around the edges (the domain is a torus), so the texture tiles.
std::vector<glm::vec2> reactionDiffusionInitialState(const TextureDesc& desc);

// One explicit Euler step from `src` into `dst` (both width * height), as the step shader does.
void reactionDiffusionStep(const std::vector<glm::vec2>& src, std::vector<glm::vec2>& dst, uint32_t width,
                           uint32_t height, const ReactionDiffusionDesc& rd);

// The CPU twin of the whole pattern: linear RGBA per texel after desc's steps.
std::vector<glm::dvec4> reactionDiffusionReference(const TextureDesc& desc);

gpu::ReactionDiffusionPush reactionDiffusionPush(const TextureDesc& desc);

// Steps a simulation takes per submission: about kReactionDiffusionCellStepsPerSubmit cell
// updates (at least one step), a fraction of a second on lavapipe, so a stop request
// (core/stop_request.h) is seen between submissions within about a second.
inline constexpr uint64_t kReactionDiffusionCellStepsPerSubmit = uint64_t(1) << 23;
int reactionDiffusionStepsPerSubmit(const TextureDesc& desc);

// Runs the simulation on the device into `job`'s state buffers (made here, with the pipelines),
// submitting the steps in chunks of reactionDiffusionStepsPerSubmit and waiting for each; throws
// StopRequested between chunks once a stop was requested.
void simulateReactionDiffusion(const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                               ProceduralJob& job);

// Records the colour pass that fills `texels` from the state simulateReactionDiffusion left in `job`.
void recordReactionDiffusionColor(VkCommandBuffer cmd, const TextureDesc& desc, const Buffer& texels,
                                  ProceduralJob& job);

}  // namespace tf
