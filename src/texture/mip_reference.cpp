// fp64 mip chain: decode, sum the taps with the product of the per-axis weights, encode with
// round-to-nearest.
#include "texture/mip_reference.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/color.h"
#include "core/half_float.h"
#include "texture/texel_format.h"

namespace tf {

namespace {

// Channel `i` (texel * 4 + channel) as the value the shader averages: unorm in code units, sRGB
// colour in linear light (alpha in code units), floats as stored.
class Decoder {
 public:
  Decoder(const TexelImage& image, ColorSpace color_space)
      : image_(image), srgb_(image.format == TexelFormat::Rgba8 && color_space == ColorSpace::Srgb) {
    for (int v = 0; v < 256; ++v) srgb_lut_[v] = srgbToLinear(v / 255.0);
  }
  double operator()(size_t i) const {
    switch (image_.format) {
      case TexelFormat::Rgba8: return srgb_ && i % 4 != 3 ? srgb_lut_[image_.bytes[i]] : double(image_.bytes[i]);
      case TexelFormat::Rgba16: {
        uint16_t v;
        std::memcpy(&v, &image_.bytes[i * 2], 2);
        return v;
      }
      case TexelFormat::Rgba16F: {
        uint16_t h;
        std::memcpy(&h, &image_.bytes[i * 2], 2);
        return halfToFloat(h);
      }
      case TexelFormat::Rgba32F: {
        float f;
        std::memcpy(&f, &image_.bytes[i * 4], 4);
        return f;
      }
    }
    return 0.0;
  }

 private:
  const TexelImage& image_;
  bool srgb_;
  double srgb_lut_[256];
};

// The taps of destination texel `i` along an axis whose source has `n` texels.
struct AxisTaps {
  uint32_t first = 0;
  uint32_t count = 1;
  double weight[3] = {1.0, 0.0, 0.0};
};

AxisTaps axisTaps(uint32_t n, uint32_t i) {
  AxisTaps t;
  if (n == 1) return t;
  t.first = 2 * i;
  if (n % 2 == 0) {
    t.count = 2;
    t.weight[0] = t.weight[1] = 0.5;
  } else {
    const double m = n / 2;
    t.count = 3;
    t.weight[0] = (m - i) / n;
    t.weight[1] = m / n;
    t.weight[2] = (i + 1.0) / n;
  }
  return t;
}

uint64_t roundToNearest(double v, double max) { return uint64_t(std::floor(std::clamp(v, 0.0, max) + 0.5)); }

void encode(const std::vector<double>& values, ColorSpace color_space, TexelImage& image) {
  image.bytes.resize(values.size() * bytesPerTexel(image.format) / 4);
  const bool srgb = image.format == TexelFormat::Rgba8 && color_space == ColorSpace::Srgb;
  for (size_t i = 0; i < values.size(); ++i) {
    switch (image.format) {
      case TexelFormat::Rgba8:
        image.bytes[i] = uint8_t(srgb && i % 4 != 3 ? roundToNearest(linearToSrgb(values[i]) * 255.0, 255.0)
                                                    : roundToNearest(values[i], 255.0));
        break;
      case TexelFormat::Rgba16: {
        uint16_t v = uint16_t(roundToNearest(values[i], 65535.0));
        std::memcpy(&image.bytes[i * 2], &v, 2);
        break;
      }
      case TexelFormat::Rgba16F: {
        uint16_t h = floatToHalf(float(values[i]));  // fp64 -> fp32 -> fp16, each to nearest even
        std::memcpy(&image.bytes[i * 2], &h, 2);
        break;
      }
      case TexelFormat::Rgba32F: {
        float f = float(values[i]);
        std::memcpy(&image.bytes[i * 4], &f, 4);
        break;
      }
    }
  }
}

}  // namespace

TexelImage referenceDownsample(const TexelImage& level, ColorSpace color_space) {
  const Decoder decode(level, color_space);
  TexelImage next;
  next.width = std::max(1u, level.width / 2);
  next.height = std::max(1u, level.height / 2);
  next.depth = std::max(1u, level.depth / 2);
  next.format = level.format;
  std::vector<double> values(size_t(next.width) * next.height * next.depth * 4, 0.0);
  double* dst = values.data();
  for (uint32_t z = 0; z < next.depth; ++z) {
    const AxisTaps tz = axisTaps(level.depth, z);
    for (uint32_t y = 0; y < next.height; ++y) {
      const AxisTaps ty = axisTaps(level.height, y);
      for (uint32_t x = 0; x < next.width; ++x, dst += 4) {
        const AxisTaps tx = axisTaps(level.width, x);
        for (uint32_t k = 0; k < tz.count; ++k)
          for (uint32_t j = 0; j < ty.count; ++j)
            for (uint32_t i = 0; i < tx.count; ++i) {
              const double w = tz.weight[k] * ty.weight[j] * tx.weight[i];
              const size_t texel =
                  (size_t(tz.first + k) * level.height + (ty.first + j)) * level.width + (tx.first + i);
              for (int c = 0; c < 4; ++c) dst[c] += w * decode(texel * 4 + c);
            }
      }
    }
  }
  encode(values, color_space, next);
  return next;
}

std::vector<TexelImage> referenceMipChain(const TexelImage& level0, ColorSpace color_space) {
  std::vector<TexelImage> chain{level0};
  while (chain.back().width > 1 || chain.back().height > 1 || chain.back().depth > 1)
    chain.push_back(referenceDownsample(chain.back(), color_space));
  return chain;
}

double linearChannel(const TexelImage& image, size_t texel, int channel, ColorSpace color_space) {
  const size_t i = texel * 4 + channel;
  switch (image.format) {
    case TexelFormat::Rgba8: {
      double v = image.bytes[i] / 255.0;
      return color_space == ColorSpace::Srgb && channel != 3 ? srgbToLinear(v) : v;
    }
    case TexelFormat::Rgba16: {
      uint16_t v;
      std::memcpy(&v, &image.bytes[i * 2], 2);
      return v / 65535.0;
    }
    case TexelFormat::Rgba16F: {
      uint16_t h;
      std::memcpy(&h, &image.bytes[i * 2], 2);
      return halfToFloat(h);
    }
    case TexelFormat::Rgba32F: {
      float f;
      std::memcpy(&f, &image.bytes[i * 4], 4);
      return f;
    }
  }
  return 0.0;
}

}  // namespace tf
