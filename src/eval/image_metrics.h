// Error metrics between two linear RGBA float images: max absolute difference, RMSE, PSNR
// (peak 1), and the counts of pixels a PNG would hide (outside [0, 1], NaN/Inf); pixels where
// `mask` is false are skipped.
#pragma once

#include <cstdint>
#include <vector>

namespace tf {

struct ImageMetrics {
  double max_abs = 0;
  double rmse = 0;
  double psnr = 0;            // dB, peak 1.0; +inf when identical
  uint64_t pixels = 0;        // compared
  uint64_t non_finite = 0;    // pixels of `a` with a NaN or Inf channel
  uint64_t out_of_range = 0;  // pixels of `a`, all finite, with a channel below 0 or above 1
};

// Pixels an 8-bit encoding clamps away or cannot hold, over R, G and B of a linear RGBA image.
struct RangeCounts {
  uint64_t out_of_range = 0;  // finite, with a channel below 0 or above 1 (ringing filters make them)
  uint64_t non_finite = 0;    // a NaN or Inf channel
};
RangeCounts countOutOfRange(const std::vector<float>& rgba);

// Compares the RGB channels (alpha is not part of the picture) over the finite pixels of `a`.
// Where `a` has no finite pixel among those compared but has NaN/Inf ones, max_abs, rmse and
// psnr are NaN: the error is unknown, not 0.
ImageMetrics compareImages(const std::vector<float>& a, const std::vector<float>& b,
                           const std::vector<bool>* mask = nullptr);

}  // namespace tf
