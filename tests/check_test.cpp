// `texfilter check`: approving goldens, passing, failing with the actual and difference images,
// tolerance files, missing and stale goldens; and OpenImageIO's idiff agreeing with our verdict
// and pixel count on the same images and thresholds.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>

#include "eval/golden.h"
#include "eval/image_writer.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

const char* kScene = R"({
  "description": "A receding checkerboard.",
  "camera": {"position": [0, 0.6, 2.5], "target": [0, 0, -2]},
  "textures": {"checker": {"pattern": "checkerboard", "size": [64, 64], "color_a": [0.8, 0.5, 0.2]}},
  "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": 4}, "uv_scale": 4}],
  "filters": ["hw-nearest", "hw-trilinear"]
})";

class CheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = dir_.write("board.json", kScene);
    auto r = check("--update --size 64x48");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
  CommandResult check(const std::string& extra = "") {
    return runCli("check " + quoted(scene_) + " --golden " + quoted(dir_ / "golden") + " -o " + quoted(dir_ / "out") +
                  " " + extra);
  }
  fs::path golden(const std::string& mode) { return dir_ / "golden" / "board" / (mode + ".png"); }
  // Adds `delta` to the red channel of the first `count` pixels of a golden.
  void perturb(const std::string& mode, size_t count, int delta) {
    Png8 png = readPng8(golden(mode));
    for (size_t p = 0; p < count; ++p) png.rgba[p * 4] = uint8_t(std::clamp(png.rgba[p * 4] + delta, 0, 255));
    writePngRgba8(golden(mode), png.width, png.height, png.rgba);
  }
  TempDir dir_;
  fs::path scene_;
};

TEST_F(CheckTest, UpdateWritesGoldensAndADefaultTolerance) {
  for (const char* mode : {"hw-nearest", "hw-trilinear"}) {
    Png8 png = readPng8(golden(mode));
    EXPECT_EQ(png.width, 64u);
    EXPECT_EQ(png.height, 48u);
  }
  GoldenTolerance t = loadTolerance(dir_ / "golden" / "board" / "tolerance.json");
  EXPECT_EQ(t.max_channel_difference, 5);
  EXPECT_DOUBLE_EQ(t.max_fraction_beyond, 0.001);
}

TEST_F(CheckTest, RendersAreDeterministicSoTheGoldensPassAtTheirOwnSize) {
  auto r = check();  // no --size: the goldens' 64x48
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("hw-trilinear"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "board-hw-nearest-actual.png")) << "nothing is written on success";
}

TEST_F(CheckTest, ChangesWithinTheToleranceStillPass) {
  perturb("hw-nearest", 64 * 48, 5);  // every pixel 5/255 off: not beyond 5
  perturb("hw-trilinear", 3, 80);     // 3 of 3072 pixels far off: 0.098% <= 0.1%
  auto r = check();
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(CheckTest, AChangedImageFailsWithTheActualImageTheDifferenceAndTheNumbers) {
  perturb("hw-trilinear", 4, 6);  // 4 of 3072 = 0.13% beyond 5/255
  auto r = check();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("4 of 3072 pixels (0.1302%) differ by more than 5/255 (max 6/255)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("board.json"), std::string::npos) << "names the scene file: " << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "board-hw-trilinear-actual.png"));
  Png8 diff = readPng8(dir_ / "out" / "board-hw-trilinear-diff.png");
  EXPECT_EQ(diff.rgba[0], 255) << "a pixel beyond the tolerance is marked red";
  EXPECT_EQ(diff.rgba[4 * 10 + 1], 0) << "an unchanged pixel is black";
  EXPECT_FALSE(fs::exists(dir_ / "out" / "board-hw-nearest-actual.png")) << "the passing mode writes nothing";
  // A looser tolerance next to the goldens lets it pass; --update approves the render again.
  dir_.write("golden/board/tolerance.json", R"({"max_channel_difference": 6})");
  EXPECT_EQ(check().exit_code, 0);
  dir_.write("golden/board/tolerance.json", R"({"max_fraction_beyond": 0.002})");
  EXPECT_EQ(check().exit_code, 0);
  dir_.write("golden/board/tolerance.json", "{}");
  EXPECT_EQ(check().exit_code, 1);
  EXPECT_EQ(check("--update").exit_code, 0);
  EXPECT_EQ(check().exit_code, 0);
}

TEST_F(CheckTest, MissingAndStaleGoldensFailUntilApproved) {
  fs::remove(golden("hw-nearest"));
  dir_.write("golden/board/hw-bilinear.png", "");  // a mode the scene does not list
  fs::copy_file(golden("hw-trilinear"), golden("hw-bilinear"), fs::copy_options::overwrite_existing);
  auto r = check();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no golden image"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("does not list"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "board-hw-nearest-actual.png"));
  auto u = check("--update");
  EXPECT_EQ(u.exit_code, 0) << u.output;
  EXPECT_FALSE(fs::exists(golden("hw-bilinear")));
  EXPECT_EQ(check().exit_code, 0);
}

TEST_F(CheckTest, ASizeMismatchFailsAndBadToleranceFilesAreBadInput) {
  auto r = check("--size 32x24");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("rendered 32x24 but the golden"), std::string::npos) << r.output;
  dir_.write("golden/board/tolerance.json", R"({"max_chanel_difference": 3})");
  auto bad = check();
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("max_chanel_difference: unknown key"), std::string::npos) << bad.output;
  dir_.write("golden/board/tolerance.json", R"({"max_fraction_beyond": 2})");
  EXPECT_EQ(check().exit_code, 2);
  dir_.write("golden/board/tolerance.json", R"({"max_fraction_beyond": 0.001})");
  dir_.write("golden/board/hw-nearest.png", "not a png");
  auto corrupt = check();
  EXPECT_EQ(corrupt.exit_code, 2) << corrupt.output;
  EXPECT_NE(corrupt.output.find("hw-nearest.png"), std::string::npos) << corrupt.output;
}

// idiff's own numbers for the same pair: its exit code (0 pass, 1 warn, 2 fail) and the count
// of pixels over the failure threshold.
struct IdiffResult {
  int exit_code = -1;
  long over = -1;
};

IdiffResult idiff(const fs::path& a, const fs::path& b, const GoldenTolerance& t) {
  // A pixel fails in idiff when a channel differs by more than `fail` (in 0..1); half a step
  // above our integer bound gives the same decision for every 8-bit difference.
  char thresholds[128];
  std::snprintf(thresholds, sizeof(thresholds), "-fail %.6f -failpercent %.6f -warn %.6f -warnpercent %.6f",
                (t.max_channel_difference + 0.5) / 255.0, 100.0 * t.max_fraction_beyond,
                (t.max_channel_difference + 0.5) / 255.0, 100.0 * t.max_fraction_beyond);
  std::string command = "idiff -v " + std::string(thresholds) + " '" + a.string() + "' '" + b.string() + "' 2>&1";
  IdiffResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::string output;
  char buffer[1024];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
  int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::smatch m;
  // "  4 pixels (0.13%) over 0.0216" (the last such line is the failure threshold's).
  std::regex over(R"(\n\s*(\d+) pixels \([^)]*\) over ([0-9.e-]+))");
  result.over = 0;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), over); it != std::sregex_iterator(); ++it)
    result.over = std::stol((*it)[1]);
  return result;
}

TEST_F(CheckTest, OpenImageIOsIdiffAgreesWithOurComparison) {
  if (std::system("idiff --help > /dev/null 2>&1") != 0) GTEST_SKIP() << "idiff (openimageio-tools) is not installed";
  const fs::path reference = golden("hw-trilinear");
  const Png8 png = readPng8(reference);
  const GoldenTolerance tolerance;
  struct Case {
    const char* name;
    size_t count;
    int delta;
  };
  for (const Case& c : {Case{"identical", 0, 0}, Case{"all within", 64 * 48, 5}, Case{"few beyond", 3, 6},
                        Case{"just too many", 4, 6}, Case{"many far off", 500, -120}}) {
    SCOPED_TRACE(c.name);
    Png8 changed = png;
    for (size_t p = 0; p < c.count; ++p)
      changed.rgba[p * 4 + 1] = uint8_t(std::clamp(changed.rgba[p * 4 + 1] + c.delta, 0, 255));
    const fs::path file = dir_ / (std::string("changed-") + std::to_string(c.count) + ".png");
    writePngRgba8(file, changed.width, changed.height, changed.rgba);
    GoldenComparison ours = compareWithGolden(changed.rgba, changed.width, changed.height, png, tolerance);
    IdiffResult theirs = idiff(reference, file, tolerance);
    EXPECT_EQ(ours.pass, theirs.exit_code == 0) << "idiff exit " << theirs.exit_code;
    EXPECT_NE(theirs.exit_code, 1) << "a warning means the thresholds were passed wrongly";
    if (c.count > 0 && c.delta != 5) EXPECT_EQ(long(ours.beyond), theirs.over);
  }
}

}  // namespace
}  // namespace tf::test
