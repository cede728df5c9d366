// Summed-area tables of 2D textures, built on the device: the table (SatTable), the choice of
// its encoding, recording the build into a command buffer (for benchmarks and batching), the
// copy floor it is measured against, and the end-to-end build the scene renderer and
// `texfilter sat` use. Layout and encodings: shaders/include/sat_lookup.glsl.
//
// The build is three compute passes (shaders/texture/sat_*.comp), all work-efficient and free of
// cross-workgroup waits: (1) one invocation per row writes the carry from the left at every
// 8-texel strip and the row total, (2) one workgroup writes the header and per-channel mean,
// (3) one invocation per 8-column strip walks down the image writing every entry. The texture is
// read twice, each entry written once.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "sat_types.h"
#include "scene/scene.h"
#include "texture/gpu_texture.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

// What a table entry holds: the values are SAT_ENCODING_* (shaders/include/sat_types.h).
enum class SatEncoding : uint32_t {
  U32 = SAT_ENCODING_U32,
  U64 = SAT_ENCODING_U64,
  F32 = SAT_ENCODING_F32,
  F32Offset = SAT_ENCODING_F32_OFFSET,
  F64Offset = SAT_ENCODING_F64_OFFSET,
};

// What the table sums per texel (SAT_SOURCE_*): 8-bit codes, sRGB decoded to linear16, 16-bit
// codes, or float values.
enum class SatSource : uint32_t {
  Unorm8 = SAT_SOURCE_UNORM8,
  Srgb8 = SAT_SOURCE_SRGB8,
  Unorm16 = SAT_SOURCE_UNORM16,
  Float = SAT_SOURCE_FLOAT,
};

std::string satEncodingName(SatEncoding encoding);  // "u32", "u64", "f32 naive", "f32 offset", "f64 offset"
// Parses the command-line spelling: u32, u64, f32, f32-offset, f64-offset.
std::optional<SatEncoding> parseSatEncoding(const std::string& name);
SatSource satSourceFor(TexelFormat format, ColorSpace color_space);
bool satSourceIsInteger(SatSource source);
// The largest stored value of one channel of one texel (255, 65535, or 0 for float: unbounded).
uint32_t satMaxStoredValue(SatSource source);
bool satEncodingIsInteger(SatEncoding encoding);
uint32_t satEntryBytes(SatEncoding encoding);  // 16 or 32 (four channels)

// The default encoding. Integer sources: u32 when the whole image's sum fits in 32 bits (then
// every box sum does: 8-bit up to 16843009 texels, so 4096x4096; 16-bit and sRGB linear16 up to
// 65537 texels), else u64. Float sources: f64 offset (fp32 entries cannot keep the
// small boxes of a large HDR image).
SatEncoding defaultSatEncoding(SatSource source, uint32_t width, uint32_t height);

// Bytes of the table buffer: header + (W+1) x (H+1) entries.
uint64_t satTableBytes(uint32_t width, uint32_t height, SatEncoding encoding);

struct SatTable {
  Buffer buffer;  // header + entries; shaders reach it by buffer.deviceAddress()
  uint32_t width = 0;
  uint32_t height = 0;
  SatEncoding encoding = SatEncoding::U32;
  SatSource source = SatSource::Unorm8;
  glm::vec4 range{1.0f};    // stored units per value unit (255, 65535 or 1)
  glm::vec4 offsets{0.0f};  // per-channel offset, stored units; filled in by buildSat (after recordSatBuild
                            // alone it is only in the header on the device)
  double build_ms = 0;      // buildSat: submit to fence

  VkDeviceAddress address() const { return buffer.deviceAddress(); }
  uint64_t bytes() const { return buffer.size(); }
};

// Scratch buffers one build needs until its commands have run.
struct SatScratch {
  Buffer strip_sums;  // dvec4 per (row, 8-texel strip): the row's sum left of the strip
  Buffer row_totals;  // dvec4 per row
};

// The build pipelines (one per pass, encoding and source, in the device's pipeline cache) and the
// sRGB linear16 table, shared by every build on one device. Not thread-safe.
class SatPipelines {
 public:
  // Throws DeviceError when the device lacks shaderInt64, shaderFloat64 or bufferDeviceAddress.
  SatPipelines(const Device& device, ShaderLibrary& shaders);

  const Device& device() const { return device_; }
  // `shader` is relative to the shader folder, e.g. "texture/sat_columns.comp".
  const Pipeline& get(const std::string& shader, SatEncoding encoding, SatSource source);
  VkDeviceAddress srgbTableAddress() const { return srgb_table_.deviceAddress(); }
  ShaderLibrary& shaders() { return shaders_; }

 private:
  const Device& device_;
  ShaderLibrary& shaders_;
  Buffer srgb_table_;
};

// Allocates a table for a width x height texture. Throws InputError when the encoding cannot
// hold the source (u32 for an image whose sum may pass 2^32, an integer encoding for float
// data) or the table exceeds the device's largest allocation.
SatTable createSatTable(const Device& device, uint32_t width, uint32_t height, SatSource source, SatEncoding encoding);
SatScratch createSatScratch(const Device& device, const SatTable& table);

// Records the build of `table` from `source` (a 2D view of the texture's format, in
// SHADER_READ_ONLY_OPTIMAL, level 0 is read). Starts with a barrier making earlier writes
// visible to compute reads; ends with one making the table visible to fragment and compute
// shader reads. `scratch` must outlive the commands.
void recordSatBuild(VkCommandBuffer cmd, SatPipelines& pipelines, const SatTable& table, VkImageView source,
                    const SatScratch& scratch);

// Records the copy floor: every texel read once, its entry written once, in `table`'s encoding
// (it overwrites the table's entries: use a table of its own).
void recordSatCopyFloor(VkCommandBuffer cmd, SatPipelines& pipelines, const SatTable& table, VkImageView source);

struct SatBuildOptions {
  std::optional<SatEncoding> encoding;  // default: defaultSatEncoding()
};

// Builds the table of a 2D texture end to end (allocate, record, submit, wait, read the offsets
// back) and appends a BuildRecord "summed-area table (<encoding>)". Throws InputError naming the
// texture when it is not 2D.
SatTable buildSat(SatPipelines& pipelines, const GpuTexture& texture, const SatBuildOptions& options,
                  std::vector<BuildRecord>* records);

// The table's entries copied back to the host, converted to fp64 in stored units (u32/u64 are
// exact up to 2^53, i.e. always): (W+1) x (H+1) x RGBA, entry (i, j) at [(j * (W+1) + i) * 4].
std::vector<double> readSatEntries(const Device& device, const SatTable& table);

}  // namespace tf
