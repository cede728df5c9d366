// The CPU twin of shaders/include/sat_lookup.glsl, used by the tests and `texfilter sat-accuracy`:
// a summed-area table with the same (W+1) x (H+1) corner layout and box formula, built from the
// same stored units (sRGB through the same linear16 table), but exact: integer data in int64,
// float data in 128-bit fixed point (2^-64 units), so each box sum is exact and rounded to fp64
// once. A plain fp64 table would itself be wrong by about 1e-16 * |S|, which for one dark texel
// of a 2048x2048 HDR image is as large as the error of the fp64 GPU table being measured.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "texture/image_file.h"
#include "texture/sat_builder.h"

namespace tf {

// round(srgbToLinear(code / 255) * 65535) for every 8-bit code: the builder uploads this table.
const std::array<uint32_t, 256>& srgbLinear16Table();

// Texel `index` (row-major) of `image` in the table's stored units for `source`.
glm::dvec4 satStoredTexel(const TexelImage& image, SatSource source, size_t index);

// Stored units per value unit (the header's range): 255, 65535 or 1.
glm::vec4 satValueRange(SatSource source);

class SatReference {
 public:
  // Throws InputError when a float value is beyond +-2^63 / (W*H) (the fixed point's range).
  SatReference(const TexelImage& image, SatSource source);

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

  // Box [lo, hi) in texel corners, clamped like sat_lookup.glsl. Stored units.
  glm::dvec4 boxSum(glm::uvec2 lo, glm::uvec2 hi) const;
  // Value units (stored / range); an empty box gives 0.
  glm::dvec4 boxMean(glm::uvec2 lo, glm::uvec2 hi) const;
  // The mean of |value| over the box: the scale relative errors are measured against (it is
  // the box mean for non-negative data, and stays meaningful when signs cancel).
  glm::dvec4 boxMeanAbs(glm::uvec2 lo, glm::uvec2 hi) const;

 private:
  template <class T>
  static glm::dvec4 corners(const std::vector<T>& table, uint32_t width, glm::uvec2 lo, glm::uvec2 hi, double unit);
  void clampBox(glm::uvec2& lo, glm::uvec2& hi) const;

  uint32_t width_ = 0;
  uint32_t height_ = 0;
  glm::dvec4 range_{1.0};
  std::vector<int64_t> integer_;     // integer sources: exact prefix sums
  std::vector<__int128> fixed_;      // float sources: prefix sums of value * 2^64
  std::vector<__int128> abs_fixed_;  // float sources with negative values: of |value| * 2^64
};

}  // namespace tf
