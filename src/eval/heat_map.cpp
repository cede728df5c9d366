// viridis, heat maps and colour bars (OpenImageIO ImageBuf, 8-bit RGBA).
#include "eval/heat_map.h"

#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tf {

namespace {

// matplotlib 3.6's viridis (CC0, by Nathaniel Smith and Stefan van der Walt) sampled at
// t = 0, 1/16, ..., 1 by matplotlib.colormaps['viridis']; linear interpolation in between.
constexpr float kViridis[17][3] = {
    {0.2670f, 0.0049f, 0.3294f}, {0.2823f, 0.0950f, 0.4173f}, {0.2788f, 0.1755f, 0.4834f}, {0.2590f, 0.2515f, 0.5247f},
    {0.2297f, 0.3224f, 0.5457f}, {0.1994f, 0.3876f, 0.5546f}, {0.1727f, 0.4488f, 0.5579f}, {0.1490f, 0.5081f, 0.5573f},
    {0.1276f, 0.5669f, 0.5506f}, {0.1206f, 0.6258f, 0.5335f}, {0.1579f, 0.6838f, 0.5017f}, {0.2461f, 0.7389f, 0.4520f},
    {0.3692f, 0.7889f, 0.3829f}, {0.5160f, 0.8312f, 0.2943f}, {0.6785f, 0.8637f, 0.1895f}, {0.8456f, 0.8873f, 0.0997f},
    {0.9932f, 0.9062f, 0.1439f}};

constexpr const char* kHeatMapFont = "DejaVuSans";
constexpr int kHeatMapTextSize = 13;
constexpr float kHeatMapBackground[4] = {0.08f, 0.08f, 0.09f, 1.0f};
constexpr float kHeatMapTextColour[4] = {0.9f, 0.9f, 0.9f, 1.0f};

OIIO::ImageBuf blank(int width, int height) {
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8));
  OIIO::ImageBufAlgo::fill(image, kHeatMapBackground);
  return image;
}

}  // namespace

std::array<float, 3> viridis(double t) {
  if (!(t > 0)) t = 0;
  if (t > 1) t = 1;
  double position = t * 16.0;
  int i = std::min(15, int(position));
  float f = float(position - i);
  return {kViridis[i][0] + f * (kViridis[i + 1][0] - kViridis[i][0]),
          kViridis[i][1] + f * (kViridis[i + 1][1] - kViridis[i][1]),
          kViridis[i][2] + f * (kViridis[i + 1][2] - kViridis[i][2])};
}

double niceScale(double max_value) {
  if (!(max_value > 0) || !std::isfinite(max_value)) return 1.0;
  double decade = std::pow(10.0, std::floor(std::log10(max_value)));
  for (double step : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (step * decade >= max_value * (1 - 1e-12)) return std::max(step * decade, max_value);
  return 10.0 * decade;
}

OIIO::ImageBuf heatMapImage(const std::vector<double>& values, int width, int height, double scale) {
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double v = values[size_t(y) * width + x];
      std::array<float, 3> c = std::isfinite(v) ? viridis(v / scale) : kNonFiniteColour;
      float pixel[4] = {c[0], c[1], c[2], 1.0f};
      image.setpixel(x, y, pixel, 4);
    }
  return image;
}

bool drawLabel(OIIO::ImageBuf& image, int x, int y, const std::string& text) {
  if (!OIIO::ImageBufAlgo::text_size("Ag", kHeatMapTextSize, kHeatMapFont).defined()) return false;
  return OIIO::ImageBufAlgo::render_text(image, x, y, text, kHeatMapTextSize, kHeatMapFont, kHeatMapTextColour);
}

OIIO::ImageBuf colourBarStrip(int width, const std::string& caption, const std::string& low, const std::string& high,
                              std::optional<double> tick) {
  OIIO::ImageBuf strip = blank(width, kColourBarHeight);
  const int margin = 4, bar_top = 20, bar_bottom = 32;
  drawLabel(strip, margin, 15, caption);
  const int bar_w = std::max(1, width - 2 * margin);
  for (int x = 0; x < bar_w; ++x) {
    std::array<float, 3> c = viridis(bar_w > 1 ? double(x) / (bar_w - 1) : 0.0);
    float pixel[4] = {c[0], c[1], c[2], 1.0f};
    for (int y = bar_top; y < bar_bottom; ++y) strip.setpixel(margin + x, y, pixel, 4);
  }
  drawLabel(strip, margin, 47, low);
  OIIO::ROI high_box = OIIO::ImageBufAlgo::text_size(high, kHeatMapTextSize, kHeatMapFont);
  drawLabel(strip, width - margin - (high_box.defined() ? high_box.width() : 0), 47, high);
  if (tick) {
    int x = margin + int(std::lround(std::clamp(*tick, 0.0, 1.0) * (bar_w - 1)));
    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    OIIO::ImageBufAlgo::render_box(strip, x, bar_top - 3, x, bar_bottom + 2, white, true);
  }
  return strip;
}

OIIO::ImageBuf linearDifferencePicture(const std::vector<float>& a, const std::vector<float>& b, int width, int height,
                                       const std::string& what, double* scale_out, int* zoom_out) {
  std::vector<double> values(size_t(width) * height);
  double max_value = 0;
  uint64_t non_finite = 0;
  for (size_t p = 0; p < values.size(); ++p) {
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
      double d = std::abs(double(a[p * 4 + c]) - double(b[p * 4 + c]));
      worst = std::isfinite(d) && std::isfinite(worst) ? std::max(worst, d) : std::numeric_limits<double>::quiet_NaN();
    }
    values[p] = worst;
    if (std::isfinite(worst))
      max_value = std::max(max_value, worst);
    else
      ++non_finite;
  }
  const double scale = niceScale(max_value);
  if (scale_out) *scale_out = scale;
  char high[32], caption[160];
  std::snprintf(high, sizeof(high), "%.3g", scale);
  std::snprintf(caption, sizeof(caption), "%s, max %.3g%s", what.c_str(), max_value,
                non_finite ? ", magenta: NaN/Inf" : "");
  // The caption stays whole: a picture narrower than its caption is enlarged by a whole factor
  // (nearest neighbour, each pixel a square block), as far as a 4096-pixel height allows, and the
  // canvas is widened beyond that.
  const int margin = 4;
  const OIIO::ROI caption_box = OIIO::ImageBufAlgo::text_size(caption, kHeatMapTextSize, kHeatMapFont);
  const int needed = caption_box.defined() ? caption_box.width() + 2 * margin + 2 : width;
  int zoom = std::max(1, (needed + width - 1) / width);
  zoom = std::max(1, std::min(zoom, 4096 / std::max(1, height)));
  if (zoom_out) *zoom_out = zoom;
  const OIIO::ImageBuf map = heatMapImage(values, width, height, scale);
  OIIO::ImageBuf zoomed = zoom == 1 ? map : blank(width * zoom, height * zoom);
  if (zoom > 1)
    for (int y = 0; y < height * zoom; ++y)
      for (int x = 0; x < width * zoom; ++x) {
        float pixel[4];
        map.getpixel(x / zoom, y / zoom, pixel, 4);
        zoomed.setpixel(x, y, pixel, 4);
      }
  const int canvas = std::max(width * zoom, needed);
  OIIO::ImageBuf picture = blank(canvas, height * zoom + kColourBarHeight);
  OIIO::ImageBufAlgo::paste(picture, 0, 0, 0, 0, zoomed);
  OIIO::ImageBufAlgo::paste(picture, 0, height * zoom, 0, 0, colourBarStrip(canvas, caption, "0", high));
  return picture;
}

std::vector<uint8_t> rgba8Bytes(const OIIO::ImageBuf& image) {
  const OIIO::ImageSpec& spec = image.spec();
  std::vector<uint8_t> bytes(size_t(spec.width) * spec.height * 4);
  image.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8, bytes.data());
  return bytes;
}

}  // namespace tf
