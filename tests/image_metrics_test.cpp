// eval/image_metrics.h: RMSE, PSNR and the NaN/Inf and out-of-range counts bench, compare and the
// reference's convergence check read.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "eval/image_metrics.h"

namespace tf {
namespace {

std::vector<float> uniformImage(size_t pixels, float value) {
  std::vector<float> rgba(pixels * 4, value);
  for (size_t p = 0; p < pixels; ++p) rgba[p * 4 + 3] = 1.0f;
  return rgba;
}

TEST(ImageMetrics, ErrorsOverTheFinitePixelsWithTheOthersCounted) {
  std::vector<float> a = uniformImage(4, 0.5f), b = uniformImage(4, 0.25f);
  a[0] = std::numeric_limits<float>::quiet_NaN();  // pixel 0
  a[4 * 1 + 2] = 1.5f;                             // pixel 1: finite, above 1
  const ImageMetrics m = compareImages(a, b);
  EXPECT_EQ(m.pixels, 3u);
  EXPECT_EQ(m.non_finite, 1u);
  EXPECT_EQ(m.out_of_range, 1u);
  EXPECT_DOUBLE_EQ(m.max_abs, 1.25);
  EXPECT_NEAR(m.rmse, std::sqrt((8 * 0.0625 + 1.5625) / 9.0), 1e-12);
  EXPECT_TRUE(std::isinf(compareImages(b, b).psnr));
}

// An all-NaN filter showed RMSE 0 and PSNR inf in bench's table, the numbers of a perfect one.
TEST(ImageMetrics, NoFinitePixelLeavesTheErrorUnknown) {
  const std::vector<float> nan = uniformImage(4, std::numeric_limits<float>::quiet_NaN());
  const ImageMetrics m = compareImages(nan, uniformImage(4, 0.5f));
  EXPECT_EQ(m.pixels, 0u);
  EXPECT_EQ(m.non_finite, 4u);
  EXPECT_TRUE(std::isnan(m.rmse));
  EXPECT_TRUE(std::isnan(m.psnr));
  EXPECT_TRUE(std::isnan(m.max_abs));
  const std::vector<bool> none(4, false);  // nothing covered: nothing wrong either
  EXPECT_EQ(compareImages(nan, nan, &none).rmse, 0.0);
}

}  // namespace
}  // namespace tf
