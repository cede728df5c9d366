// Error metrics between two linear RGBA float images: max absolute difference, RMSE, PSNR
// (peak 1), and NaN/Inf counts; pixels where `mask` is false are skipped.
#pragma once

#include <cstdint>
#include <vector>

namespace tf {

struct ImageMetrics {
  double max_abs = 0;
  double rmse = 0;
  double psnr = 0;          // dB, peak 1.0; +inf when identical
  uint64_t pixels = 0;      // compared
  uint64_t non_finite = 0;  // pixels of `a` with a NaN or Inf channel
};

// Compares the RGB channels (alpha is not part of the picture).
ImageMetrics compareImages(const std::vector<float>& a, const std::vector<float>& b,
                           const std::vector<bool>* mask = nullptr);

}  // namespace tf
