// Image error metrics.
#include "eval/image_metrics.h"

#include <cmath>
#include <limits>

namespace tf {

ImageMetrics compareImages(const std::vector<float>& a, const std::vector<float>& b, const std::vector<bool>* mask) {
  ImageMetrics m;
  double sum_sq = 0;
  const size_t pixels = a.size() / 4;
  for (size_t p = 0; p < pixels; ++p) {
    if (mask && !(*mask)[p]) continue;
    bool finite = true;
    for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(a[p * 4 + c]);
    if (!finite) {
      ++m.non_finite;
      continue;
    }
    ++m.pixels;
    bool in_range = true;
    for (int c = 0; c < 3; ++c) in_range = in_range && a[p * 4 + c] >= 0.0f && a[p * 4 + c] <= 1.0f;
    m.out_of_range += !in_range;
    for (int c = 0; c < 3; ++c) {
      double d = double(a[p * 4 + c]) - double(b[p * 4 + c]);
      sum_sq += d * d;
      m.max_abs = std::max(m.max_abs, std::abs(d));
    }
  }
  if (m.pixels == 0 && m.non_finite > 0) {
    // Not one finite pixel to measure: the error is unknown, not 0 (tables print NaN, JSON null).
    m.rmse = m.psnr = m.max_abs = std::numeric_limits<double>::quiet_NaN();
    return m;
  }
  m.rmse = m.pixels ? std::sqrt(sum_sq / (3.0 * m.pixels)) : 0;
  m.psnr = m.rmse > 0 ? 20.0 * std::log10(1.0 / m.rmse) : std::numeric_limits<double>::infinity();
  return m;
}

RangeCounts countOutOfRange(const std::vector<float>& rgba) {
  RangeCounts counts;
  for (size_t p = 0; p + 3 < rgba.size(); p += 4) {
    bool finite = true, in_range = true;
    for (int c = 0; c < 3; ++c) {
      finite = finite && std::isfinite(rgba[p + c]);
      in_range = in_range && rgba[p + c] >= 0.0f && rgba[p + c] <= 1.0f;
    }
    counts.non_finite += !finite;
    counts.out_of_range += finite && !in_range;
  }
  return counts;
}

}  // namespace tf
