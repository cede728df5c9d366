// Row-prefix tables of 2D textures, built on the device (shaders/texture/row_prefix.comp): per
// texel row the fp64 running integral of the row's linear interpolation (layout:
// shaders/include/row_prefix_types.h), and its column sums (shaders/texture/row_prefix_columns.comp).
// The ground truth (src/eval/reference.cpp) integrates the bilinear reconstruction exactly along
// texture rows with the first, and over a rectangle between texel centres with the second.
#pragma once

#include <cstdint>
#include <vector>

#include "texture/gpu_texture.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

struct RowPrefixTable {
  Buffer buffer;   // (W + 1) x H dvec4 entries; shaders reach it by buffer.deviceAddress()
  Buffer columns;  // (W + 1) x (H + 1) dvec4 entries: the column sums
  uint32_t width = 0;
  uint32_t height = 0;
  double build_seconds = 0;  // submit to fence
};

uint64_t rowPrefixTableBytes(uint32_t width, uint32_t height);
uint64_t columnPrefixTableBytes(uint32_t width, uint32_t height);

// Builds the table of level 0 of a 2D texture (in SHADER_READ_ONLY_OPTIMAL) and its column sums.
// Throws InputError when the texture is not 2D or a table exceeds the device's largest allocation.
RowPrefixTable buildRowPrefixTable(const Device& device, ShaderLibrary& shaders, const GpuTexture& texture);

// A table's entries copied back to the host, in its layout (rowPrefixEntry, columnPrefixEntry):
// [index * 4 + channel] (tests).
std::vector<double> readRowPrefixEntries(const Device& device, const RowPrefixTable& table);
std::vector<double> readColumnPrefixEntries(const Device& device, const RowPrefixTable& table);

}  // namespace tf
