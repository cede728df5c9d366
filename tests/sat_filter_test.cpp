// The `sat` mode's box integral (its CPU twin, which the shader matches pixel by pixel in
// custom_filter_test.cpp) against brute force: every texel cell the box overlaps, weighted by
// the overlap area, with the wrap mode applied per cell. Boxes cross the repeat seam, span
// several periods, and leave the texture under clamp and border modes.
#include <gtest/gtest.h>

#include <random>

#include "filters/cpu_filters.h"

namespace tf::test {
namespace {

CpuTexture randomSatTexture(int w, int h, WrapMode wrap_u, WrapMode wrap_v) {
  CpuTexture t;
  t.dimension = 2;
  t.sizes = {{w, h, 1}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0, 1);
  std::vector<glm::dvec4> texels(size_t(w) * h);
  for (auto& v : texels) v = {value(rng), value(rng), value(rng), 1};
  t.levels = {texels};
  t.wrap = {wrap_u, wrap_v, WrapMode::Repeat};
  t.border = {0.25, 0.5, 0.75, 1};
  return t;
}

glm::dvec4 bruteForceMean(const CpuTexture& t, glm::dvec2 lo, glm::dvec2 hi) {
  glm::dvec4 sum(0);
  for (int y = int(std::floor(lo.y)); y < int(std::ceil(hi.y)); ++y)
    for (int x = int(std::floor(lo.x)); x < int(std::ceil(hi.x)); ++x) {
      double ox = std::min(hi.x, x + 1.0) - std::max(lo.x, double(x));
      double oy = std::min(hi.y, y + 1.0) - std::max(lo.y, double(y));
      if (ox > 0 && oy > 0) sum += ox * oy * t.fetch({x, y, 0}, 0);
    }
  return sum / ((hi.x - lo.x) * (hi.y - lo.y));
}

void expectBoxMean(const CpuTexture& t, glm::dvec2 centre, glm::dvec2 half) {
  // A footprint whose bounding box is centre +- half (texels): dx along x, dy along y.
  CpuFootprint f{{centre.x / t.sizes[0].x, centre.y / t.sizes[0].y, 0}, {2 * half.x, 0, 0}, {0, 2 * half.y, 0}};
  glm::dvec4 got = cpuSat(t, buildCpuSat(t), f);
  glm::dvec4 want = bruteForceMean(t, centre - half, centre + half);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 1e-9) << "centre " << centre.x << "," << centre.y;
}

TEST(SatFilterTest, BoxAcrossTheRepeatSeamEqualsItsWrappedPieces) {
  CpuTexture t = randomSatTexture(7, 5, WrapMode::Repeat, WrapMode::Repeat);
  expectBoxMean(t, {0.3, 0.1}, {1.6, 2.35});    // crosses both seams
  expectBoxMean(t, {-40.7, 13.2}, {9.3, 6.1});  // several periods, far from the origin
  expectBoxMean(t, {3.5, 2.5}, {0.5, 0.5});     // one texel: exactly that texel
  EXPECT_NEAR(cpuSat(t, buildCpuSat(t), {{3.5 / 7, 2.5 / 5, 0}, {1, 0, 0}, {0, 1, 0}}).r, t.fetch({3, 2, 0}, 0).r,
              1e-12);
}

TEST(SatFilterTest, MirroredClampAndBorderBoxes) {
  expectBoxMean(randomSatTexture(7, 5, WrapMode::MirroredRepeat, WrapMode::MirroredRepeat), {-3.2, 11.4}, {5.1, 3.3});
  expectBoxMean(randomSatTexture(7, 5, WrapMode::ClampToEdge, WrapMode::MirroredRepeat), {-2.2, 4.4}, {3.1, 1.7});
  expectBoxMean(randomSatTexture(7, 5, WrapMode::ClampToEdge, WrapMode::ClampToEdge), {8.9, -1.3}, {2.5, 2.5});
  expectBoxMean(randomSatTexture(7, 5, WrapMode::ClampToBorder, WrapMode::Repeat), {6.4, 2.0}, {2.2, 4.0});
  expectBoxMean(randomSatTexture(7, 5, WrapMode::ClampToBorder, WrapMode::ClampToBorder), {-1.0, -1.0}, {2.5, 1.5});
}

TEST(SatFilterTest, KnownRectangleMeanIsExact) {
  CpuTexture t = randomSatTexture(16, 16, WrapMode::Repeat, WrapMode::Repeat);
  glm::dvec4 sum(0);
  for (int y = 4; y < 12; ++y)
    for (int x = 2; x < 6; ++x) sum += t.fetch({x, y, 0}, 0);
  CpuFootprint f{{4.0 / 16, 8.0 / 16, 0}, {4, 0, 0}, {0, 8, 0}};  // the box [2,6) x [4,12)
  glm::dvec4 got = cpuSat(t, buildCpuSat(t), f);
  EXPECT_NEAR(got.r, sum.r / 32, 1e-12);
  EXPECT_NEAR(got.g, sum.g / 32, 1e-12);
}

}  // namespace
}  // namespace tf::test
