// `texfilter bench-build`: times building a 2D mip chain four ways on the same texture (the
// compute chain, the vkCmdBlitImage chain, the fp64 CPU reference, and the copy floor that moves
// the chain's bytes without filtering) and, next to it, the summed-area table build and its copy
// floor (texture/sat_builder.h), for RGBA8 UNORM, RGBA8 sRGB and RGBA16F. GPU timestamps around
// the recorded commands, cross-checked with the submit-to-fence wall clock; one warm-up run,
// then the median of the runs.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tf {

class Device;
class ShaderLibrary;

struct BenchBuildOptions {
  std::vector<uint32_t> sizes{1024, 2048, 4096};  // square textures
  int runs = 5;                                   // timed runs after one warm-up
  bool sat = true;                                // also time the summed-area table build
};

// Medians over the runs, in milliseconds.
struct BenchTiming {
  double gpu_ms = 0;   // timestamps around everything the build records
  double part_ms = 0;  // timestamps around its main part (see BenchBuildRow)
  double wall_ms = 0;  // submit to fence
  double cpu_ms = 0;   // process CPU time from submit to fence (lavapipe's worker threads): on a
                       // busy machine it moves less than the clocks do
};

struct BenchBuildRow {
  uint32_t size = 0;
  TexelFormat format = TexelFormat::Rgba8;
  ColorSpace color_space = ColorSpace::Srgb;
  uint32_t levels = 0;
  uint64_t bytes_read = 0;     // by the chain's dispatches (and the copy floor's): levels 0..n-2
  uint64_t bytes_written = 0;  // levels 1..n-1
  // From level 0 in a buffer (where an upload leaves it) to every level in the image:
  BenchTiming compute;              // part: the dispatches; then every level copied into the image
  BenchTiming copy_floor;           // part: the floor's dispatches (same bytes, no filtering); then the copy
  std::optional<BenchTiming> blit;  // level 0 copied into the image, then part: the blit chain
  double cpu_ms = 0;                // fp64 reference (texture/mip_reference), one thread, wall clock
  // Summed-area table of the same level 0 and its copy floor (part = gpu).
  std::optional<BenchTiming> sat;
  std::optional<BenchTiming> sat_floor;
  std::string sat_note;  // the encoding, or why the SAT columns are empty
};

std::vector<BenchBuildRow> runBuildBenchmark(const Device& device, ShaderLibrary& shaders,
                                             const BenchBuildOptions& options, std::ostream* progress);

// The Markdown table (with the ratios the targets are stated in) and the JSON of every number.
std::string benchBuildMarkdown(const std::vector<BenchBuildRow>& rows, const std::string& device_name, int runs);
nlohmann::json benchBuildJson(const std::vector<BenchBuildRow>& rows, const std::string& device_name, int runs);

}  // namespace tf
