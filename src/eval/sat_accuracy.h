// The numerical-stability cases of the summed-area tables (strips, all-255, random 8/16-bit,
// one bright texel, HDR, mixed signs), measured on the device through sat_lookup.glsl against
// the exact CPU twin (texture/sat_reference.h), and the build time against the copy floor.
// `texfilter sat-accuracy` prints the tables; tests/sat_test.cpp asserts on the same numbers.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "texture/gpu_texture.h"
#include "texture/image_file.h"
#include "texture/sat_builder.h"
#include "texture/sat_query.h"

namespace tf {

class Device;

struct SatAccuracyCase {
  std::string name;         // e.g. "random-u8"
  std::string description;  // e.g. "uniform random 8-bit codes"
  uint32_t width = 0;
  uint32_t height = 0;
  TexelFormat format = TexelFormat::Rgba8;
  ColorSpace color_space = ColorSpace::Linear;
  std::function<TexelImage()> make;  // deterministic
  std::vector<glm::uvec2> focus;     // texels that boxes are also placed on (the bright texel)
};

// Every case, in report order.
std::vector<SatAccuracyCase> satAccuracyCases();
const SatAccuracyCase& satAccuracyCase(const std::string& name);  // throws InputError if unknown

// The encodings a case is measured with: the default (integer) one for integer data, the three
// float ones (naive baseline first) for float data.
std::vector<SatEncoding> satAccuracyEncodings(const SatAccuracyCase& c);

enum SatBoxClass { kOneTexel, kSmallBoxes, kLargeBoxes, kWholeImage, kBoxClassCount };
const char* satBoxClassName(int box_class);  // "one texel", "small (2-16)", ...

struct SatAccuracyRow {
  std::string case_name;
  std::string description;
  uint32_t width = 0;
  uint32_t height = 0;
  SatEncoding encoding = SatEncoding::U32;
  uint64_t table_bytes = 0;
  bool integer = false;     // errors are absolute, in value units (and must be 0)
  bool exact_sums = false;  // integer: every box sum equals the exact integer sum
  size_t boxes = 0;
  // Per box class: the largest error of a box mean over its boxes and the four channels.
  // Float data: |mean - exact| / (box mean of |value|), i.e. relative to the box mean for
  // non-negative data. Integer data: |mean - exact| in value units.
  double max_error[kBoxClassCount] = {0, 0, 0, 0};
};

// The box list of a case: `per_class` boxes of each class (plus the whole image, plus boxes on
// the focus texels), from a fixed seed.
std::vector<std::pair<int, SatBox>> satAccuracyBoxes(const SatAccuracyCase& c, uint32_t per_class);

// Uploads a host image as a sampled 2D texture (SHADER_READ_ONLY_OPTIMAL) for the SAT build.
GpuTexture uploadSatSourceImage(const Device& device, const TexelImage& image, ColorSpace color_space,
                                const std::string& name);

// Builds the case's image and exact reference once, then a table per encoding, and measures.
std::vector<SatAccuracyRow> measureSatAccuracy(SatPipelines& pipelines, const SatAccuracyCase& c,
                                               const std::vector<SatEncoding>& encodings, uint32_t per_class);

// A Markdown table of the rows.
std::string formatSatAccuracyTable(const std::vector<SatAccuracyRow>& rows);

struct SatTiming {
  std::string what;  // "4096x4096 rgba8 (u32)"
  uint64_t table_bytes = 0;
  double build_ms = 0;  // median GPU time of recordSatBuild
  double copy_ms = 0;   // median GPU time of recordSatCopyFloor
};

// GPU timestamps around the build and the copy floor of `texture`, median of `repeats` each.
SatTiming timeSatBuild(SatPipelines& pipelines, const GpuTexture& texture, SatEncoding encoding, int repeats);
std::string formatSatTimingTable(const std::vector<SatTiming>& rows);

}  // namespace tf
