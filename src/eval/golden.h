// Golden-image comparison: a rendered image, encoded to
// 8-bit sRGB exactly as its PNG would be, against an approved PNG, with a per-scene tolerance
// (the largest channel difference a pixel may have, and the fraction of pixels allowed beyond
// it). Used by `texfilter check`; a test checks that OpenImageIO's idiff agrees.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tf {

// Defaults chosen for this project (5/255 per channel, 0.1% of the pixels): lavapipe's renders are
// identical from run to run, so the tolerance only absorbs other CPUs and driver builds.
struct GoldenTolerance {
  int max_channel_difference = 5;      // in 8-bit steps (0..255), any of R, G, B, A
  double max_fraction_beyond = 0.001;  // of all pixels, 0..1
};

// Reads `tolerance.json` ({"max_channel_difference": 5, "max_fraction_beyond": 0.001}, both
// optional, no other keys); throws InputError naming the file and the key on a bad value.
GoldenTolerance loadTolerance(const std::filesystem::path& file);
std::string toleranceJson(const GoldenTolerance& tolerance);

struct Png8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // 4 channels (grey and RGB files are expanded, alpha 255)
};

// Throws InputError when the file is missing, not a PNG OpenImageIO can decode, or empty.
Png8 readPng8(const std::filesystem::path& file);

struct GoldenComparison {
  int max_difference = 0;  // largest channel difference, 8-bit steps
  uint64_t beyond = 0;     // pixels with a channel difference above the tolerance
  uint64_t pixels = 0;
  double fraction = 0;  // beyond / pixels
  bool size_matches = true;
  bool pass = false;
};

// `actual` and `golden` are 8-bit RGBA; a size mismatch fails.
GoldenComparison compareWithGolden(const std::vector<uint8_t>& actual, uint32_t actual_width, uint32_t actual_height,
                                   const Png8& golden, const GoldenTolerance& tolerance);

}  // namespace tf
