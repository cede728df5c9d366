// The golden workflow's typed verdicts without a device: an image judged against goldens written
// here (pass, warn, fail by each of the three rules, size mismatch, no golden), per-mode bounds in
// tolerance.json, stale goldens, which files of a scene's folder count as goldens, the labels and
// names each verdict prints, and what a new run clears from the output folder.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include "core/errors.h"

#include "eval/golden_check.h"
#include "eval/image_metrics.h"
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
  EXPECT_EQ(set_.tolerance.scene.max_channel_difference, 3);
  EXPECT_DOUBLE_EQ(set_.tolerance.scene.max_fraction_beyond, 0.01);
  EXPECT_EQ(set_.tolerance.scene.fail_block, 3);  // the defaults where the file is silent
  EXPECT_EQ(set_.tolerance.scene.hard_max_channel_difference, 255);
  EXPECT_EQ(set_.tolerance.scene.warn_channel_difference, 0);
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
  EXPECT_EQ(j.verdict, GoldenVerdict::Warn);  // within the fail bounds, beyond the warn bound (0)
  EXPECT_TRUE(j.comparison.pass);
  EXPECT_EQ(j.comparison.warn_beyond, 200u);
  EXPECT_EQ(j.comparison.beyond, 1u);
  EXPECT_EQ(j.comparison.max_difference, 100);
  EXPECT_EQ(j.golden, set_.files.at("hw-nearest"));
}

TEST_F(GoldenCheckTest, TooManyPixelsBeyondTheToleranceFail) {
  ActualImage off = golden_;
  for (int p = 0; p < 3; ++p) off.rgba[size_t(p) * 4 + 1] += 4;  // 3 of 200 = 1.5% beyond 3/255
  GoldenJudgement j = judgeAgainstGolden(set_, "hw-trilinear", off);
  EXPECT_EQ(j.verdict, GoldenVerdict::Fail);
  EXPECT_EQ(j.comparison.beyond, 3u);
  EXPECT_TRUE(j.comparison.fraction_fails);
  EXPECT_FALSE(j.comparison.block_fails);  // three pixels in a row are no 3x3 patch
  EXPECT_EQ(j.golden_image.width, 20u);
  EXPECT_STREQ(goldenVerdictLabel(j.verdict), "FAIL");
  EXPECT_STREQ(goldenVerdictName(j.verdict), "fail");
  EXPECT_NE(goldenFailureReasons(j.comparison, j.tolerance).find("3 of 200 pixels (1.5000%)"), std::string::npos);
}

TEST_F(GoldenCheckTest, ADifferentSizeIsASizeMismatchAndAMissingGoldenIsNoGolden) {
  GoldenJudgement size = judgeAgainstGolden(set_, "hw-nearest", grey(10, 20, 100));
  EXPECT_EQ(size.verdict, GoldenVerdict::SizeMismatch);
  EXPECT_STREQ(goldenVerdictName(size.verdict), "size_mismatch");
  GoldenJudgement none = judgeAgainstGolden(set_, "hw-bilinear", golden_);
  EXPECT_EQ(none.verdict, GoldenVerdict::NoGolden);
  EXPECT_EQ(none.golden, dir_ / "golden" / "board" / "hw-bilinear.png");
  EXPECT_STREQ(goldenVerdictLabel(none.verdict), "NO GOLDEN");
  EXPECT_STREQ(goldenVerdictName(none.verdict), "no_golden");
}

TEST_F(GoldenCheckTest, GoldensOfModesNotRenderedAreStale) {
  auto stale = staleGoldens(set_, {"hw-nearest"});
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale.begin()->first, "hw-trilinear");
  EXPECT_TRUE(staleGoldens(set_, {"hw-nearest", "hw-trilinear"}).empty());
  EXPECT_STREQ(goldenVerdictLabel(GoldenVerdict::Stale), "STALE");
  EXPECT_STREQ(goldenVerdictName(GoldenVerdict::Stale), "stale_golden");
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

// The case that let a visible bug through: an 8x8 magenta patch in a 256x256 image is 64 pixels,
// 0.098%, inside the 0.1% fraction; the patch rule fails it. Isolated pixels as far apart as the
// two drivers' edge pixels (243/255, scattered or in a 2-pixel-wide line) still pass.
TEST(GoldenGate, AnEightByEightPatchFailsWhereTheFractionAloneWouldPassIt) {
  Png8 golden{256, 256, std::vector<uint8_t>(256 * 256 * 4, 128)};
  const GoldenTolerance defaults;
  std::vector<uint8_t> patch = golden.rgba;
  for (uint32_t y = 100; y < 108; ++y)
    for (uint32_t x = 40; x < 48; ++x) {
      uint8_t* p = &patch[(size_t(y) * 256 + x) * 4];
      p[0] = 255, p[1] = 0, p[2] = 255;
    }
  GoldenComparison c = compareWithGolden(patch, 256, 256, golden, defaults);
  EXPECT_EQ(c.beyond, 64u);
  EXPECT_FALSE(c.fraction_fails);
  EXPECT_TRUE(c.block_fails);
  EXPECT_EQ(c.blocks, 36u);  // 6x6 positions of a 3x3 window inside 8x8
  EXPECT_EQ(c.block_x, 40u);
  EXPECT_EQ(c.block_y, 100u);
  EXPECT_FALSE(c.pass);
  EXPECT_NE(goldenFailureReasons(c, defaults).find("a 3x3 patch at (40, 100)"), std::string::npos);

  GoldenTolerance no_block = defaults;
  no_block.fail_block = 0;
  EXPECT_TRUE(compareWithGolden(patch, 256, 256, golden, no_block).pass);

  std::vector<uint8_t> edge = golden.rgba;  // a 2-pixel-wide line 30 long and 4 strays: 64 pixels
  for (uint32_t y = 10; y < 40; ++y)
    for (uint32_t x : {y, y + 1}) edge[(size_t(y) * 256 + x) * 4 + 1] = 128 + 115;
  for (uint32_t p : {5000u, 9000u, 20000u, 60000u}) edge[size_t(p) * 4] = 0;
  c = compareWithGolden(edge, 256, 256, golden, defaults);
  EXPECT_EQ(c.beyond, 64u);
  EXPECT_EQ(c.blocks, 0u);
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(c.warn);
}

TEST(GoldenGate, OnePixelBeyondTheHardCapFailsWhateverTheFraction) {
  Png8 golden{100, 100, std::vector<uint8_t>(100 * 100 * 4, 50)};
  std::vector<uint8_t> actual = golden.rgba;
  actual[4 * 4321 + 2] = 50 + 101;
  GoldenTolerance t;
  EXPECT_TRUE(compareWithGolden(actual, 100, 100, golden, t).pass);  // 1 of 10000 is inside 0.1%
  t.hard_max_channel_difference = 100;
  GoldenComparison c = compareWithGolden(actual, 100, 100, golden, t);
  EXPECT_TRUE(c.hard_fails);
  EXPECT_EQ(c.hard_beyond, 1u);
  EXPECT_FALSE(c.pass);
  EXPECT_NE(goldenFailureReasons(c, t).find("1 pixel(s) differ by more than the hard cap 100/255"), std::string::npos);
  t.hard_max_channel_difference = 101;  // the cap is "more than", as max_channel_difference
  EXPECT_TRUE(compareWithGolden(actual, 100, 100, golden, t).pass);
}

TEST(GoldenGate, TheWarnTierAndNanInTheRenderWarnButPass) {
  Png8 golden{10, 10, std::vector<uint8_t>(10 * 10 * 4, 50)};
  std::vector<uint8_t> actual = golden.rgba;
  actual[0] = 52;
  GoldenTolerance t;
  EXPECT_TRUE(compareWithGolden(actual, 10, 10, golden, t).warn);
  t.warn_channel_difference = 2;
  EXPECT_FALSE(compareWithGolden(actual, 10, 10, golden, t).warn);
  t.warn_channel_difference = 1;
  t.warn_fraction_beyond = 0.01;  // 1 of 100 pixels is not more than 1%
  EXPECT_FALSE(compareWithGolden(actual, 10, 10, golden, t).warn);
  EXPECT_FALSE(compareWithGolden(golden.rgba, 10, 10, golden, GoldenTolerance{}).warn);

  std::vector<float> render(4 * 4, 0.5f);
  render[0] = std::nanf("");
  render[5] = 1.25f;   // ringing above 1
  render[10] = -0.5f;  // and below 0
  render[15] = 7.0f;   // alpha is not counted
  RangeCounts range = countOutOfRange(render);
  EXPECT_EQ(range.non_finite, 1u);
  EXPECT_EQ(range.out_of_range, 2u);
}

class ToleranceFileTest : public ::testing::Test {
 protected:
  ToleranceFile load(const std::string& text) {
    dir_.write("tolerance.json", text);
    return loadTolerance(dir_ / "tolerance.json", &modes_);
  }
  std::string error(const std::string& text) {
    try {
      load(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  TempDir dir_;
  std::vector<std::string> modes_{"hw-nearest", "hw-trilinear", "lanczos2", "aniso-16"};
};

TEST_F(ToleranceFileTest, AModeOrAGlobOfModesGetsItsOwnBoundsOverTheScenes) {
  ToleranceFile t = load(R"({"max_channel_difference": 4, "warn_channel_difference": 1,
      "modes": {"hw-*": {"max_channel_difference": 9}, "hw-nearest": {"fail_block": 0},
                "*": {"max_fraction_beyond": 0.5}}})");
  EXPECT_EQ(t.forMode("hw-nearest").fail_block, 0);              // the exact name wins over an earlier glob
  EXPECT_EQ(t.forMode("hw-nearest").max_channel_difference, 4);  // unnamed keys: the scene's
  EXPECT_EQ(t.forMode("hw-trilinear").max_channel_difference, 9);
  EXPECT_DOUBLE_EQ(t.forMode("hw-trilinear").max_fraction_beyond, 0.001);  // the first glob that matches
  EXPECT_EQ(t.forMode("hw-trilinear").warn_channel_difference, 1);
  EXPECT_DOUBLE_EQ(t.forMode("lanczos2").max_fraction_beyond, 0.5);
  EXPECT_EQ(t.forMode("lanczos2").max_channel_difference, 4);
  EXPECT_EQ(load("{}").forMode("lanczos2").max_channel_difference, 5);
}

TEST_F(ToleranceFileTest, UnknownKeysModesNoModeMatchesAndBadValuesAreErrorsNamingTheKey) {
  const std::string file = (dir_ / "tolerance.json").string();
  EXPECT_EQ(error(R"({"modes": {"lancoz2": {"fail_block": 0}}})"),
            file +
                ": modes: lancoz2: names none of the scene's modes; did you mean 'lanczos2'?; the scene's modes "
                "and goldens: hw-nearest, hw-trilinear, lanczos2, aniso-16");
  EXPECT_EQ(error(R"({"modes": {"lanczos2": {"fail_blok": 0}}})"),
            file +
                ": modes: lanczos2: fail_blok: unknown key; did you mean 'fail_block'?; allowed here: "
                "max_channel_difference, max_fraction_beyond, fail_block, hard_max_channel_difference, "
                "warn_channel_difference, warn_fraction_beyond");
  EXPECT_NE(error(R"({"mode": {}})").find(": mode: unknown key; did you mean 'modes'?"), std::string::npos);
  EXPECT_EQ(error(R"({"modes": {"lanczos2": {"modes": {}}}})").find("modes: unknown key") != std::string::npos, true);
  EXPECT_EQ(error(R"({"fail_block": 256})"), file + ": fail_block: expected an integer from 0 to 255");
  EXPECT_EQ(error(R"({"warn_fraction_beyond": -1})"), file + ": warn_fraction_beyond: expected a number from 0 to 1");
  EXPECT_EQ(error(R"({"modes": []})"),
            file + ": modes: expected an object of mode names or globs, each with its bounds");
  EXPECT_EQ(error(R"({"modes": {"hw-*": 3}})"), file + ": modes: hw-*: expected an object of bounds");
  EXPECT_EQ(error(R"({"modes": {"hw-*": {"fail_block": 1, "fail_block": 2}}})"), file + ": fail_block: duplicate key");
  EXPECT_EQ(error(R"({"modes": {"hw-*": {}, "hw-*": {}}})"), file + ": hw-*: duplicate key");
  // the same key in two objects is no duplicate
  EXPECT_EQ(error(R"({"fail_block": 1, "modes": {"hw-*": {"fail_block": 2}}})"), "");
}

// tolerance.json's JSON Schema, checked by python3-jsonschema (a validator nobody here wrote), and
// the parser give the same verdict on every shipped tolerance.json and on files at the edges.
TEST_F(ToleranceFileTest, TheSchemaAndTheParserAgree) {
  const fs::path schema = dir_.write("tolerance.schema.json", toleranceSchema().dump(2));
  std::vector<std::pair<std::string, bool>> cases = {
      {"{}", true},
      {R"({"max_channel_difference": 255, "max_fraction_beyond": 1, "fail_block": 0})", true},
      {R"({"modes": {"hw-*": {"warn_channel_difference": 3, "warn_fraction_beyond": 0.5}}})", true},
      {R"({"max_channel_difference": 256})", false},
      {R"({"max_channel_difference": 2.5})", false},
      {R"({"max_fraction_beyond": 1.01})", false},
      {R"({"hard_max_channel_difference": -1})", false},
      {R"({"fail_blok": 3})", false},
      {R"({"modes": {"hw-*": {"modes": {}}}})", false},
      {R"({"modes": {"hw-*": {"fail_block": 300}}})", false},
      {R"({"modes": {"": {}}})", false},
      {R"({"modes": []})", false},
      {"[]", false},
  };
  std::vector<fs::path> files;
  for (size_t i = 0; i < cases.size(); ++i)
    files.push_back(dir_.write("case" + std::to_string(i) + ".json", cases[i].first));
  for (const char* folder : {"golden", "golden-swiftshader"})
    for (const auto& entry : fs::directory_iterator(fs::path(TEXFILTER_SOURCE_DIR) / "tests" / folder))
      if (fs::exists(entry.path() / "tolerance.json")) {
        files.push_back(entry.path() / "tolerance.json");
        cases.emplace_back("", true);
      }
  const fs::path script = dir_.write("validate.py", R"(import json, sys
import jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)
for name in sys.argv[2:]:
    print("ok" if not list(validator.iter_errors(json.load(open(name)))) else "invalid")
)");
  std::string command = "/usr/bin/python3 '" + script.string() + "' '" + schema.string() + "'";
  for (const auto& file : files) command += " '" + file.string() + "'";
  const CommandResult r = runShell(command);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  for (size_t i = 0; i < files.size(); ++i) {
    std::string verdict;
    ASSERT_TRUE(std::getline(lines, verdict)) << r.output;
    bool parsed = true;
    try {
      loadTolerance(files[i]);
    } catch (const InputError&) {
      parsed = false;
    }
    EXPECT_EQ(verdict == "ok", cases[i].second) << files[i] << ": " << cases[i].first;
    EXPECT_EQ(parsed, cases[i].second) << files[i] << ": " << cases[i].first;
  }
}

TEST(CheckOutputFolder, ANewRunRemovesWhatTheLastListedAndFailureRecordsButNothingElse) {
  TempDir dir;
  const fs::path out = dir / "out";
  dir.write("out/a-actual.png", "x");
  dir.write("out/a-failure.json", "{}");
  dir.write("out/old-failure.json", "{}");  // a record an older run left without a list
  dir.write("out/index.html", "x");
  dir.write("out/mine.txt", "the user's");
  dir.write("outside.txt", "beyond the folder");
  dir.write(std::string("out/") + kCheckRunFile,
            R"({"files": ["a-actual.png", "a-failure.json", "index.html", "../outside.txt", ".."]})");
  clearPreviousCheckRun(out);
  for (const char* gone : {"a-actual.png", "a-failure.json", "old-failure.json", "index.html", kCheckRunFile})
    EXPECT_FALSE(fs::exists(out / gone)) << gone;
  EXPECT_TRUE(fs::exists(out / "mine.txt"));
  EXPECT_TRUE(fs::exists(dir / "outside.txt"));
  dir.write(std::string("out/") + kCheckRunFile, "not json");
  EXPECT_NO_THROW(clearPreviousCheckRun(out));
  EXPECT_TRUE(fs::exists(out / "mine.txt"));
}

}  // namespace
}  // namespace tf::test
