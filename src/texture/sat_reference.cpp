// Exact CPU summed-area tables for measuring the GPU ones.
#include "texture/sat_reference.h"

#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "core/color.h"
#include "core/errors.h"

namespace tf {

namespace {

constexpr int kFractionBits = 64;

glm::dvec4 loadTexel(const TexelImage& image, size_t index) {
  const uint8_t* p = image.bytes.data();
  switch (image.format) {
    case TexelFormat::Rgba8: {
      const uint8_t* t = p + index * 4;
      return {t[0], t[1], t[2], t[3]};
    }
    case TexelFormat::Rgba16: {
      uint16_t t[4];
      std::memcpy(t, p + index * 8, 8);
      return {t[0], t[1], t[2], t[3]};
    }
    case TexelFormat::Rgba16F: {
      uint16_t t[4];
      std::memcpy(t, p + index * 8, 8);
      return {glm::unpackHalf1x16(t[0]), glm::unpackHalf1x16(t[1]), glm::unpackHalf1x16(t[2]),
              glm::unpackHalf1x16(t[3])};
    }
    case TexelFormat::Rgba32F: {
      float t[4];
      std::memcpy(t, p + index * 16, 16);
      return {t[0], t[1], t[2], t[3]};
    }
  }
  return glm::dvec4(0.0);
}

// Prefix sums over the (W+1) x (H+1) corner grid, in place of per-texel values at (x+1, y+1).
template <class T>
void prefixSums(std::vector<T>& table, uint32_t width, uint32_t height) {
  const size_t pitch = size_t(width) + 1;
  for (uint32_t j = 1; j <= height; ++j) {
    T run[4] = {0, 0, 0, 0};
    for (uint32_t i = 1; i <= width; ++i) {
      T* e = &table[(j * pitch + i) * 4];
      const T* above = &table[((j - 1) * pitch + i) * 4];
      for (int c = 0; c < 4; ++c) {
        run[c] += e[c];
        e[c] = run[c] + above[c];
      }
    }
  }
}

__int128 toFixed(double v) { return static_cast<__int128>(std::ldexp(v, kFractionBits)); }

}  // namespace

const std::array<uint32_t, 256>& srgbLinear16Table() {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (int code = 0; code < 256; ++code)
      t[code] = static_cast<uint32_t>(std::lround(srgbToLinear(code / 255.0) * 65535.0));
    return t;
  }();
  return table;
}

glm::dvec4 satStoredTexel(const TexelImage& image, SatSource source, size_t index) {
  glm::dvec4 t = loadTexel(image, index);
  if (source == SatSource::Srgb8) {
    const auto& lut = srgbLinear16Table();
    return {lut[size_t(t.r)], lut[size_t(t.g)], lut[size_t(t.b)], t.a * 257.0};
  }
  return t;
}

glm::vec4 satValueRange(SatSource source) {
  switch (source) {
    case SatSource::Unorm8: return glm::vec4(255.0f);
    case SatSource::Srgb8:
    case SatSource::Unorm16: return glm::vec4(65535.0f);
    case SatSource::Float: return glm::vec4(1.0f);
  }
  return glm::vec4(1.0f);
}

SatReference::SatReference(const TexelImage& image, SatSource source)
    : width_(image.width), height_(image.height), range_(glm::dvec4(satValueRange(source))) {
  const size_t pitch = size_t(width_) + 1;
  const size_t entries = pitch * (size_t(height_) + 1) * 4;
  if (satSourceIsInteger(source)) {
    integer_.assign(entries, 0);
    for (uint32_t y = 0; y < height_; ++y)
      for (uint32_t x = 0; x < width_; ++x) {
        glm::dvec4 v = satStoredTexel(image, source, size_t(y) * width_ + x);
        int64_t* e = &integer_[((y + 1) * pitch + x + 1) * 4];
        for (int c = 0; c < 4; ++c) e[c] = static_cast<int64_t>(v[c]);
      }
    prefixSums(integer_, width_, height_);
    return;
  }
  const double limit = std::ldexp(1.0, 63) / (double(width_) * double(height_));
  fixed_.assign(entries, 0);
  bool negative = false;
  for (uint32_t y = 0; y < height_; ++y)
    for (uint32_t x = 0; x < width_; ++x) {
      glm::dvec4 v = satStoredTexel(image, source, size_t(y) * width_ + x);
      __int128* e = &fixed_[((y + 1) * pitch + x + 1) * 4];
      for (int c = 0; c < 4; ++c) {
        if (!(std::abs(v[c]) < limit))
          throw InputError("SAT reference: texel (" + std::to_string(x) + ", " + std::to_string(y) +
                           ") has a value beyond the exact reference's range (|v| < " + std::to_string(limit) + ")");
        e[c] = toFixed(v[c]);
        negative = negative || v[c] < 0.0;
      }
    }
  if (negative) {
    abs_fixed_ = fixed_;
    for (auto& v : abs_fixed_) v = v < 0 ? -v : v;
    prefixSums(abs_fixed_, width_, height_);
  }
  prefixSums(fixed_, width_, height_);
}

void SatReference::clampBox(glm::uvec2& lo, glm::uvec2& hi) const {
  hi = glm::min(hi, glm::uvec2(width_, height_));
  lo = glm::min(lo, hi);
}

template <class T>
glm::dvec4 SatReference::corners(const std::vector<T>& table, uint32_t width, glm::uvec2 lo, glm::uvec2 hi,
                                 double unit) {
  const size_t pitch = size_t(width) + 1;
  auto at = [&](uint32_t i, uint32_t j) { return &table[(j * pitch + i) * 4]; };
  const T* ur = at(hi.x, hi.y);
  const T* ul = at(lo.x, hi.y);
  const T* lr = at(hi.x, lo.y);
  const T* ll = at(lo.x, lo.y);
  glm::dvec4 sum;
  for (int c = 0; c < 4; ++c) sum[c] = static_cast<double>((ur[c] - ul[c]) - (lr[c] - ll[c])) * unit;
  return sum;
}

glm::dvec4 SatReference::boxSum(glm::uvec2 lo, glm::uvec2 hi) const {
  clampBox(lo, hi);
  if (!integer_.empty()) return corners(integer_, width_, lo, hi, 1.0);
  return corners(fixed_, width_, lo, hi, std::ldexp(1.0, -kFractionBits));
}

glm::dvec4 SatReference::boxMean(glm::uvec2 lo, glm::uvec2 hi) const {
  clampBox(lo, hi);
  double area = double(hi.x - lo.x) * double(hi.y - lo.y);
  if (area == 0.0) return glm::dvec4(0.0);
  return boxSum(lo, hi) / range_ / area;
}

glm::dvec4 SatReference::boxMeanAbs(glm::uvec2 lo, glm::uvec2 hi) const {
  if (abs_fixed_.empty()) return glm::abs(boxMean(lo, hi));
  clampBox(lo, hi);
  double area = double(hi.x - lo.x) * double(hi.y - lo.y);
  if (area == 0.0) return glm::dvec4(0.0);
  return corners(abs_fixed_, width_, lo, hi, std::ldexp(1.0, -kFractionBits)) / range_ / area;
}

}  // namespace tf
