// Gray-Scott reaction-diffusion: host initial state, device steps (in bounded submissions), and the CPU twin.
#include "texture/reaction_diffusion.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "core/stop_request.h"
#include "integer_hash.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/pipeline_cache.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

double unitHash(uint32_t seed, uint32_t index, uint32_t axis) {
  return double(gpu::lowbias32(axis + gpu::lowbias32(index + gpu::lowbias32(seed))) >> 8) / 16777216.0;
}

// Distance along one axis of a torus of `period`.
double wrappedDistance(double a, double b, double period) {
  double d = std::fabs(a - b);
  return std::min(d, period - d);
}

}  // namespace

std::vector<glm::vec2> reactionDiffusionInitialState(const TextureDesc& desc) {
  const ReactionDiffusionDesc& rd = desc.procedural.reaction_diffusion;
  const uint32_t w = desc.size[0], h = desc.size[1];
  std::vector<glm::vec2> state(size_t(w) * h, glm::vec2(1.0f, 0.0f));
  const double radius = std::max(1.0, double(rd.spot_radius) * w);
  for (int s = 0; s < rd.spots; ++s) {
    const double cx = unitHash(desc.procedural.seed, uint32_t(s), 0) * w;
    const double cy = unitHash(desc.procedural.seed, uint32_t(s), 1) * h;
    const int r = int(std::ceil(radius));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        // The texel whose centre is nearest (cx + dx, cy + dy), wrapped onto the torus.
        int64_t x = (int64_t(std::floor(cx)) + dx) % int64_t(w), y = (int64_t(std::floor(cy)) + dy) % int64_t(h);
        if (x < 0) x += w;
        if (y < 0) y += h;
        double ex = wrappedDistance(x + 0.5, cx, w), ey = wrappedDistance(y + 0.5, cy, h);
        if (ex * ex + ey * ey <= radius * radius) state[size_t(y) * w + size_t(x)] = glm::vec2(0.5f, 0.25f);
      }
  }
  return state;
}

void reactionDiffusionStep(const std::vector<glm::vec2>& src, std::vector<glm::vec2>& dst, uint32_t width,
                           uint32_t height, const ReactionDiffusionDesc& rd) {
  const int w = int(width), h = int(height);
  auto at = [&](int x, int y) { return src[size_t((y + h) % h) * width + size_t((x + w) % w)]; };
  dst.resize(src.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      glm::vec2 c = at(x, y);
      glm::vec2 edges = at(x + 1, y) + at(x - 1, y) + at(x, y + 1) + at(x, y - 1);
      glm::vec2 corners = at(x + 1, y + 1) + at(x - 1, y + 1) + at(x + 1, y - 1) + at(x - 1, y - 1);
      glm::vec2 lap = float(RD_EDGE_WEIGHT) * edges + float(RD_CORNER_WEIGHT) * corners - c;
      float u = c.x, v = c.y;
      float uvv = u * v * v;
      float du = rd.diffusion_u * lap.x - uvv + rd.feed * (1.0f - u);
      float dv = rd.diffusion_v * lap.y + uvv - (rd.feed + rd.kill) * v;
      dst[size_t(y) * width + size_t(x)] = glm::clamp(c + rd.time_step * glm::vec2(du, dv), 0.0f, 1.0f);
    }
}

std::vector<glm::dvec4> reactionDiffusionReference(const TextureDesc& desc) {
  std::vector<glm::vec2> state = reactionDiffusionInitialState(desc), next;
  for (int i = 0; i < desc.procedural.reaction_diffusion.steps; ++i) {
    reactionDiffusionStep(state, next, desc.size[0], desc.size[1], desc.procedural.reaction_diffusion);
    std::swap(state, next);
  }
  std::vector<glm::dvec4> texels;
  texels.reserve(state.size());
  const glm::dvec4 a = desc.procedural.color_a, b = desc.procedural.color_b;
  for (const glm::vec2& s : state) texels.push_back(glm::mix(b, a, std::clamp(double(s.x) - s.y, 0.0, 1.0)));
  return texels;
}

gpu::ReactionDiffusionPush reactionDiffusionPush(const TextureDesc& desc) {
  const ReactionDiffusionDesc& rd = desc.procedural.reaction_diffusion;
  gpu::ReactionDiffusionPush push{};
  push.size = {desc.size[0], desc.size[1], uint32_t(texelEncoding(desc.format, desc.color_space)), 0};
  push.rates = {rd.diffusion_u, rd.diffusion_v, rd.feed, rd.kill};
  push.step = {rd.time_step, 0, 0, 0};
  push.color_a = desc.procedural.color_a;
  push.color_b = desc.procedural.color_b;
  return push;
}

int reactionDiffusionStepsPerSubmit(const TextureDesc& desc) {
  const uint64_t cells = std::max<uint64_t>(1, uint64_t(desc.size[0]) * desc.size[1]);
  return int(std::clamp<uint64_t>(kReactionDiffusionCellStepsPerSubmit / cells, 1, 1u << 20));
}

void simulateReactionDiffusion(const Device& device, ShaderLibrary& shaders, const TextureDesc& desc,
                               ProceduralJob& job) {
  const VkDeviceSize state_bytes = VkDeviceSize(desc.size[0]) * desc.size[1] * sizeof(glm::vec2);
  if (state_bytes > device.properties().limits.maxStorageBufferRange)
    throw InputError("textures." + desc.name + ".size: the reaction-diffusion state (" + std::to_string(state_bytes) +
                     " bytes) exceeds the device's maxStorageBufferRange of " +
                     std::to_string(device.properties().limits.maxStorageBufferRange));
  // The initial state goes straight into the first buffer (host-visible, coherent: the writes
  // are visible to the submission that follows).
  std::vector<glm::vec2> initial = reactionDiffusionInitialState(desc);
  job.state[0] = Buffer(device, state_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true,
                        "reaction-diffusion state 0 of texture '" + desc.name + "'");
  std::memcpy(job.state[0].mapped(), initial.data(), state_bytes);
  job.state[1] = Buffer(device, state_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false,
                        "reaction-diffusion state 1 of texture '" + desc.name + "'");

  job.step_pipeline = &device.pipelines().compute(shaders, "texture/reaction_diffusion_step.comp");
  job.pipeline = &device.pipelines().compute(shaders, "texture/reaction_diffusion_color.comp");

  const gpu::ReactionDiffusionPush push = reactionDiffusionPush(desc);
  const uint32_t groups_x = groupCount(desc.size[0], RD_GROUP_SIZE), groups_y = groupCount(desc.size[1], RD_GROUP_SIZE);
  VkDescriptorBufferInfo state_info[2] = {{job.state[0].handle(), 0, VK_WHOLE_SIZE},
                                          {job.state[1].handle(), 0, VK_WHOLE_SIZE}};
  const int steps = desc.procedural.reaction_diffusion.steps;
  const int chunk = reactionDiffusionStepsPerSubmit(desc);
  for (int first = 0; first < steps; first += chunk) {
    throwIfStopRequested();
    const int last = std::min(steps, first + chunk);
    device.submitAndWait([&](VkCommandBuffer cmd) {
      // The previous chunk's writes (an earlier submission) before this chunk's reads.
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      job.step_pipeline->bind(cmd);
      job.step_pipeline->pushConstants(cmd, &push, sizeof(push));
      for (int i = first; i < last; ++i) {
        job.step_pipeline->pushDescriptors(
            cmd, {writeBuffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &state_info[i % 2]),
                  writeBuffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &state_info[(i + 1) % 2])});
        vkCmdDispatch(cmd, groups_x, groups_y, 1);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      }
    });
  }
  throwIfStopRequested();
}

void recordReactionDiffusionColor(VkCommandBuffer cmd, const TextureDesc& desc, const Buffer& texels,
                                  ProceduralJob& job) {
  const gpu::ReactionDiffusionPush push = reactionDiffusionPush(desc);
  const uint32_t groups_x = groupCount(desc.size[0], RD_GROUP_SIZE), groups_y = groupCount(desc.size[1], RD_GROUP_SIZE);
  const int steps = desc.procedural.reaction_diffusion.steps;
  VkDescriptorBufferInfo state_info{job.state[steps % 2].handle(), 0, VK_WHOLE_SIZE};
  VkDescriptorBufferInfo texel_info{texels.handle(), 0, VK_WHOLE_SIZE};
  // The simulation's last writes (earlier submissions) before the colour pass reads them.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  job.pipeline->bind(cmd);
  job.pipeline->pushDescriptors(cmd, {writeBuffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &state_info),
                                      writeBuffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &texel_info)});
  job.pipeline->pushConstants(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, groups_x, groups_y, 1);
}

}  // namespace tf
