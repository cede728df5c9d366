// Device-side box queries (shaders/texture/sat_query.comp).
#include "texture/sat_query.h"

#include <cstring>

#include "sat_types.h"
#include "vk/device.h"

namespace tf {

std::vector<SatBoxResult> querySatBoxes(SatPipelines& pipelines, const SatTable& table,
                                        const std::vector<SatBox>& boxes) {
  if (boxes.empty()) return {};
  const Device& device = pipelines.device();
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  Buffer box_buffer(device, boxes.size() * sizeof(glm::uvec4), usage, true, "summed-area table query boxes");
  auto* dst = box_buffer.as<glm::uvec4>();
  for (size_t i = 0; i < boxes.size(); ++i) dst[i] = {boxes[i].lo, boxes[i].hi};
  Buffer results(device, boxes.size() * 2 * sizeof(glm::dvec4), usage, true, "summed-area table query results");

  gpu::SatQueryPush push{};
  auto split = [](VkDeviceAddress a, uint32_t& lo, uint32_t& hi) {
    lo = uint32_t(a);
    hi = uint32_t(a >> 32);
  };
  split(table.address(), push.table.x, push.table.y);
  split(box_buffer.deviceAddress(), push.table.z, push.table.w);
  split(results.deviceAddress(), push.result.x, push.result.y);
  push.result.z = static_cast<uint32_t>(boxes.size());
  const Pipeline& pipeline = pipelines.get("texture/sat_query.comp", table.encoding, table.source);
  device.submitAndWait([&](VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    pipeline.bind(cmd);
    pipeline.pushConstants(cmd, &push, sizeof(push));
    vkCmdDispatch(cmd, groupCount(push.result.z, SAT_QUERY_GROUP_SIZE), 1, 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  std::vector<SatBoxResult> out(boxes.size());
  const auto* r = results.as<glm::dvec4>();
  for (size_t i = 0; i < boxes.size(); ++i) out[i] = {r[2 * i], r[2 * i + 1]};
  return out;
}

}  // namespace tf
