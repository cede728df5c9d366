// Golden-image comparison: a rendered image, encoded to 8-bit sRGB exactly as its PNG would be,
// against an approved PNG, within a scene's tolerance.json (pass, warn and fail tiers, per mode
// where the file says so). Used by `texfilter check`; a test checks that OpenImageIO's idiff
// agrees on the counts.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace tf {

// One image's bounds, three tiers as idiff's -warn/-fail/-hardfail (the model, not its defaults).
// A pixel's difference is its largest channel difference in 8-bit steps (0..255, any of R, G, B, A).
// The image fails when more than max_fraction_beyond of its pixels differ by more than
// max_channel_difference, when any pixel differs by more than hard_max_channel_difference, or when
// a fail_block x fail_block square of pixels all differ by more than max_channel_difference (a
// visible patch, whatever the fraction); it warns when more than warn_fraction_beyond differ by
// more than warn_channel_difference, or when the rendered image holds NaN or Inf. The defaults were
// chosen for this project from its measurements (docs/measurements.md, "The golden gate"): lavapipe
// renders bit-identically run to run, and where lavapipe and SwiftShader differ within the
// fraction, the differing pixels are isolated edge pixels (up to 243/255 apart) that never fill a
// 3x3 square, while an 8x8 bug fills 36 of them.
struct GoldenTolerance {
  int max_channel_difference = 5;
  double max_fraction_beyond = 0.001;  // of all pixels, 0..1
  int fail_block = 3;                  // 0 turns the block rule off
  int hard_max_channel_difference = 255;
  int warn_channel_difference = 0;
  double warn_fraction_beyond = 0.0;
};

// A scene's tolerance.json: the scene's bounds and, under "modes", bounds for a mode or a glob of
// modes (fnmatch(3), "hw-*"), each key falling back to the scene's.
struct ToleranceFile {
  GoldenTolerance scene;
  std::vector<std::pair<std::string, GoldenTolerance>> modes;  // in the file's order
  // An exact name wins, then the first glob that matches, then the scene's bounds.
  const GoldenTolerance& forMode(const std::string& mode) const;
};

// Reads `tolerance.json` (every key optional, no unknown keys: {"max_channel_difference": 5,
// "max_fraction_beyond": 0.001, "fail_block": 3, "hard_max_channel_difference": 255,
// "warn_channel_difference": 0, "warn_fraction_beyond": 0, "modes": {"lanczos*": {...}}});
// throws InputError naming the file and the key on a bad value, and on a "modes" entry that names
// none of `known_modes` (the scene's modes and goldens; null: not checked).
ToleranceFile loadTolerance(const std::filesystem::path& file, const std::vector<std::string>* known_modes = nullptr);
std::string toleranceJson(const GoldenTolerance& tolerance);
// The JSON Schema (draft 7) of tolerance.json, from the table the parser reads (`texfilter schema
// --tolerance`; installed as share/texfilter/tolerance.schema.json).
nlohmann::ordered_json toleranceSchema();
nlohmann::ordered_json toleranceObject(const GoldenTolerance& tolerance);

struct Png8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // 4 channels (grey and RGB files are expanded, alpha 255)
};

// Throws InputError when the file is missing, not a PNG OpenImageIO can decode, or empty.
Png8 readPng8(const std::filesystem::path& file);

struct GoldenComparison {
  int max_difference = 0;  // largest channel difference, 8-bit steps
  uint64_t beyond = 0;     // pixels differing by more than max_channel_difference
  uint64_t pixels = 0;
  double fraction = 0;                // beyond / pixels
  uint64_t hard_beyond = 0;           // pixels differing by more than hard_max_channel_difference
  uint64_t blocks = 0;                // fail_block squares whose pixels are all beyond (overlapping ones counted)
  uint32_t block_x = 0, block_y = 0;  // the first such square's top-left pixel (row-major order)
  uint64_t warn_beyond = 0;           // pixels differing by more than warn_channel_difference
  bool size_matches = true;
  bool fraction_fails = false, hard_fails = false, block_fails = false;
  bool pass = false;  // none of the three fails (a warning still passes)
  bool warn = false;  // passes, with more than warn_fraction_beyond beyond warn_channel_difference
};

// `actual` and `golden` are 8-bit RGBA; a size mismatch fails.
GoldenComparison compareWithGolden(const std::vector<uint8_t>& actual, uint32_t actual_width, uint32_t actual_height,
                                   const Png8& golden, const GoldenTolerance& tolerance);

// Why a comparison fails, in words ("3 of 200 pixels (1.5000%) differ by more than 5/255 ...;
// a 3x3 patch at (4, 7) ..."); empty when it passes.
std::string goldenFailureReasons(const GoldenComparison& comparison, const GoldenTolerance& tolerance);

}  // namespace tf
