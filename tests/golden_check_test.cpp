// The golden workflow's typed verdicts without a device: an image judged against goldens written
// here (pass, beyond the tolerance, size mismatch, no golden), stale goldens, which files of a
// scene's folder count as goldens, and the labels and record kinds each verdict prints.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "eval/golden_check.h"
#include "eval/image_writer.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

ActualImage grey(uint32_t width, uint32_t height, uint8_t value) {
  ActualImage image{width, height, std::vector<uint8_t>(size_t(width) * height * 4, value)};
  for (size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 255;
  return image;
}

class GoldenCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_.name = "board";
    golden_ = grey(20, 10, 100);  // 200 pixels: 0.1% is a fifth of a pixel
    fs::create_directories(dir_ / "golden" / "board");
    for (const char* mode : {"hw-nearest", "hw-trilinear"})
      writePngRgba8(dir_ / "golden" / "board" / (std::string(mode) + ".png"), golden_.width, golden_.height,
                    golden_.rgba);
    dir_.write("golden/board/notes.png", "not a mode");  // not ours: ignored
    dir_.write("golden/board/tolerance.json", R"({"max_channel_difference": 3, "max_fraction_beyond": 0.01})");
    set_ = loadGoldenSet(dir_ / "golden", scene_);
  }
  TempDir dir_;
  SceneDesc scene_;
  ActualImage golden_;
  GoldenSet set_;
};

TEST_F(GoldenCheckTest, TheSetHoldsTheModesGoldensAndTheTolerance) {
  ASSERT_EQ(set_.files.size(), 2u);
  EXPECT_TRUE(set_.files.count("hw-nearest"));
  EXPECT_TRUE(set_.files.count("hw-trilinear"));
  EXPECT_EQ(set_.tolerance.max_channel_difference, 3);
  EXPECT_DOUBLE_EQ(set_.tolerance.max_fraction_beyond, 0.01);
  auto size = goldenSize(set_);
  ASSERT_TRUE(size);
  EXPECT_EQ(*size, std::make_pair(20u, 10u));
  EXPECT_FALSE(isGoldenName("notes.png", scene_));
  EXPECT_FALSE(isGoldenName("hw-nearest.jpg", scene_));
  EXPECT_TRUE(isGoldenName("hw-nearest.png", scene_));
}

TEST_F(GoldenCheckTest, AnIdenticalImageOrOneWithinTheTolerancePasses) {
  EXPECT_EQ(judgeAgainstGolden(set_, "hw-nearest", golden_).verdict, GoldenVerdict::Pass);
  ActualImage off = golden_;
  for (size_t p = 0; p < off.rgba.size(); p += 4) off.rgba[p] += 3;  // every pixel 3/255 off: not beyond 3
  off.rgba[0] = 200;                                                 // 1 of 200 pixels far off: 0.5% <= 1%
  GoldenJudgement j = judgeAgainstGolden(set_, "hw-nearest", off);
  EXPECT_EQ(j.verdict, GoldenVerdict::Pass);
  EXPECT_EQ(j.comparison.beyond, 1u);
  EXPECT_EQ(j.comparison.max_difference, 100);
  EXPECT_EQ(j.golden, set_.files.at("hw-nearest"));
}

TEST_F(GoldenCheckTest, TooManyPixelsBeyondTheToleranceFail) {
  ActualImage off = golden_;
  for (int p = 0; p < 3; ++p) off.rgba[size_t(p) * 4 + 1] += 4;  // 3 of 200 = 1.5% beyond 3/255
  GoldenJudgement j = judgeAgainstGolden(set_, "hw-trilinear", off);
  EXPECT_EQ(j.verdict, GoldenVerdict::BeyondTolerance);
  EXPECT_EQ(j.comparison.beyond, 3u);
  EXPECT_EQ(j.golden_image.width, 20u);
  EXPECT_STREQ(goldenVerdictLabel(j.verdict), "FAIL");
  EXPECT_STREQ(goldenFailureKind(j.verdict), "beyond_tolerance");
}

TEST_F(GoldenCheckTest, ADifferentSizeIsASizeMismatchAndAMissingGoldenIsNoGolden) {
  GoldenJudgement size = judgeAgainstGolden(set_, "hw-nearest", grey(10, 20, 100));
  EXPECT_EQ(size.verdict, GoldenVerdict::SizeMismatch);
  EXPECT_STREQ(goldenFailureKind(size.verdict), "size_mismatch");
  GoldenJudgement none = judgeAgainstGolden(set_, "hw-bilinear", golden_);
  EXPECT_EQ(none.verdict, GoldenVerdict::NoGolden);
  EXPECT_EQ(none.golden, dir_ / "golden" / "board" / "hw-bilinear.png");
  EXPECT_STREQ(goldenVerdictLabel(none.verdict), "NO GOLDEN");
  EXPECT_STREQ(goldenFailureKind(none.verdict), "no_golden");
}

TEST_F(GoldenCheckTest, GoldensOfModesNotRenderedAreStale) {
  auto stale = staleGoldens(set_, {"hw-nearest"});
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale.begin()->first, "hw-trilinear");
  EXPECT_TRUE(staleGoldens(set_, {"hw-nearest", "hw-trilinear"}).empty());
  EXPECT_STREQ(goldenVerdictLabel(GoldenVerdict::Stale), "STALE");
  EXPECT_STREQ(goldenFailureKind(GoldenVerdict::Stale), "stale_golden");
}

TEST_F(GoldenCheckTest, GoldensOfTwoSizesAndAMistypedRootAreBadInput) {
  const ActualImage small = grey(4, 4, 0);
  writePngRgba8(set_.files.at("hw-trilinear"), small.width, small.height, small.rgba);
  EXPECT_THROW(goldenSize(set_), InputError);
  EXPECT_THROW(checkGoldenRootNotAFile(dir_ / "golden" / "board" / "tolerance.json", "x"), InputError);
  EXPECT_NO_THROW(checkGoldenRootNotAFile(dir_ / "missing", "x"));
  EXPECT_THROW(checkGoldenRootHoldsScenes(dir_ / "missing", "x", {scene_}), InputError);
  SceneDesc other;
  other.name = "other";
  EXPECT_THROW(checkGoldenRootHoldsScenes(dir_ / "golden", "x", {other}), InputError);
  EXPECT_NO_THROW(checkGoldenRootHoldsScenes(dir_ / "golden", "x", {other, scene_}));
}

}  // namespace
}  // namespace tf::test
