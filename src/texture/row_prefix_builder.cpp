// Row-prefix table build on the device (shaders/texture/row_prefix.comp), then its column sums
// (shaders/texture/row_prefix_columns.comp).
#include "texture/row_prefix_builder.h"

#include <cstring>

#include "core/errors.h"
#include "row_prefix_types.h"
#include "vk/device.h"
#include "vk/image_readback.h"
#include "vk/pipeline_cache.h"
#include "vk/pipelines.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

constexpr const char* kRowPrefixShader = "texture/row_prefix.comp";
constexpr const char* kColumnPrefixShader = "texture/row_prefix_columns.comp";

// The fp64 entries of one of the table's buffers.
std::vector<double> readBack(const Device& device, const Buffer& buffer) {
  const std::vector<uint8_t> bytes = readBufferBytes(device, buffer);
  std::vector<double> entries(bytes.size() / sizeof(double));
  std::memcpy(entries.data(), bytes.data(), entries.size() * sizeof(double));
  return entries;
}

}  // namespace

uint64_t rowPrefixTableBytes(uint32_t width, uint32_t height) {
  return (uint64_t(width) + 1) * uint64_t(height) * ROW_PREFIX_ENTRY_BYTES;
}

uint64_t columnPrefixTableBytes(uint32_t width, uint32_t height) {
  return (uint64_t(width) + 1) * (uint64_t(height) + 1) * ROW_PREFIX_ENTRY_BYTES;
}

RowPrefixTable buildRowPrefixTable(const Device& device, ShaderLibrary& shaders, const GpuTexture& texture) {
  if (texture.dimension != 2)
    throw InputError("textures." + texture.name + ": a row-prefix table needs a 2D texture; '" + texture.name +
                     "' is " + std::to_string(texture.dimension) + "D");
  RowPrefixTable table;
  table.width = texture.extent.width;
  table.height = texture.extent.height;
  const uint64_t bytes = rowPrefixTableBytes(table.width, table.height);
  const uint64_t column_bytes = columnPrefixTableBytes(table.width, table.height);
  const uint64_t limit = device.maxAllocationSize();
  if (column_bytes > limit)
    throw InputError("textures." + texture.name + ": its row-prefix table's column sums need " +
                     std::to_string(column_bytes) + " bytes, more than " + device.name() + " can allocate at once (" +
                     std::to_string(limit) + ")");
  const VkBufferUsageFlags usage =
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  table.buffer = Buffer(device, bytes, usage, false, "row-prefix table of textures." + texture.name);
  table.columns = Buffer(device, column_bytes, usage, false, "column sums of textures." + texture.name);
  const Pipeline& pipeline = device.pipelines().compute(shaders, kRowPrefixShader);
  const Pipeline& column_pipeline = device.pipelines().compute(shaders, kColumnPrefixShader);
  gpu::RowPrefixPush push{};
  const VkDeviceAddress address = table.buffer.deviceAddress(), column_address = table.columns.deviceAddress();
  push.size = {table.width, table.height, uint32_t(address), uint32_t(address >> 32)};
  push.columns = {uint32_t(column_address), uint32_t(column_address >> 32), 0u, 0u};
  VkDescriptorImageInfo image_info{VK_NULL_HANDLE, texture.image.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  table.build_seconds = device.submitAndWait([&](VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    pipeline.bind(cmd);
    pipeline.pushDescriptors(cmd, {writeImage(0, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, &image_info)});
    pipeline.pushConstants(cmd, &push, sizeof(push));
    vkCmdDispatch(cmd, groupCount(table.height, ROW_PREFIX_GROUP_SIZE), 1, 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    column_pipeline.bind(cmd);
    column_pipeline.pushConstants(cmd, &push, sizeof(push));
    vkCmdDispatch(cmd, groupCount(table.width + 1, ROW_PREFIX_GROUP_SIZE), 1, 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  });
  return table;
}

std::vector<double> readRowPrefixEntries(const Device& device, const RowPrefixTable& table) {
  return readBack(device, table.buffer);
}

std::vector<double> readColumnPrefixEntries(const Device& device, const RowPrefixTable& table) {
  return readBack(device, table.columns);
}

}  // namespace tf
