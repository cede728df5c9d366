// `texfilter check`: approving goldens, passing, failing with the actual and difference images,
// tolerance files, missing and stale goldens; and OpenImageIO's idiff agreeing with our verdict
// and pixel count on the same images and thresholds.
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>

#include "eval/failure_index.h"
#include "eval/golden.h"
#include "eval/golden_check.h"
#include "eval/golden_failure.h"
#include "eval/heat_map.h"
#include "eval/image_writer.h"
#include "eval/run_info.h"
#include "junit_reader.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

const char* kCheckScene = R"({
  "description": "A receding checkerboard.",
  "camera": {"position": [0, 0.6, 2.5], "target": [0, 0, -2]},
  "textures": {"checker": {"pattern": "checkerboard", "size": [64, 64], "color_a": [0.8, 0.5, 0.2]}},
  "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": 4}, "uv_scale": 4}],
  "filters": ["hw-nearest", "hw-trilinear"]
})";

class CheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = dir_.write("board.json", kCheckScene);
    auto r = check("--update --size 64x48");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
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
  GoldenTolerance t = loadTolerance(dir_ / "golden" / "board" / "tolerance.json").scene;
  EXPECT_EQ(t.max_channel_difference, 5);
  EXPECT_DOUBLE_EQ(t.max_fraction_beyond, 0.001);
}

TEST_F(CheckTest, ApprovingTheSameImagesAgainWritesTheSameBytes) {
  const std::string before = readFile(golden("hw-trilinear"));
  auto in = OIIO::ImageInput::open(golden("hw-trilinear").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("texfilter:mode"), "hw-trilinear");
  EXPECT_EQ(in->spec().get_string_attribute("texfilter:command"), "") << "nothing that changes from run to run";
  EXPECT_EQ(in->spec().get_string_attribute("DateTime"), "");
  in.reset();
  ::sleep(1);  // a date in the file would now differ
  ASSERT_EQ(check("--update --size 64x48").exit_code, 0);
  EXPECT_EQ(readFile(golden("hw-trilinear")), before) << "goldens are kept in git: no churn without a change";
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
  EXPECT_NE(r.output.find("4 of 3072 pixels (0.1302%) differ by more than 5/255, at most 0.1000% may (max 6/255)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("board.json"), std::string::npos) << "names the scene file: " << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "board-hw-trilinear-actual.png"));
  EXPECT_NE(r.output.find("board-hw-trilinear-side-by-side.png"), std::string::npos) << r.output;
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

TEST_F(CheckTest, AFailureShowsExpectedActualAndDifferenceSideBySideWithTheFailingPixelsBoxed) {
  Png8 expected = readPng8(golden("hw-trilinear"));
  for (uint32_t x = 20; x < 24; ++x) {  // pixels (20..23, 10) beyond 5/255
    uint8_t& g = expected.rgba[(10 * 64 + x) * 4 + 1];
    g = uint8_t(g > 128 ? g - 6 : g + 6);
  }
  writePngRgba8(golden("hw-trilinear"), expected.width, expected.height, expected.rgba);
  ASSERT_EQ(check().exit_code, 1);
  const Png8 actual = readPng8(dir_ / "out" / "board-hw-trilinear-actual.png");
  const Png8 sheet = readPng8(dir_ / "out" / "board-hw-trilinear-side-by-side.png");
  const uint32_t zoom = 4;  // 64 pixels wide: each pixel drawn as 4x4 to make a 256-pixel panel
  ASSERT_EQ(sideBySideZoom(64), int(zoom));
  ASSERT_EQ(sideBySideZoom(256), 1);
  ASSERT_EQ(sheet.width, 3 * zoom * 64u) << "three panels of the image's width";
  ASSERT_EQ(sheet.height, zoom * 48u + kColourBarHeight) << "the image's height and the captions with the colour bar";
  EXPECT_EQ(readPng8(dir_ / "out" / "board-hw-trilinear-expected.png").rgba, expected.rgba)
      << "the golden is copied beside the other pictures";
  const uint32_t w = zoom * 64;
  // Image pixel (x, y) of a panel, at the centre of its block.
  auto at = [&](uint32_t panel, uint32_t x, uint32_t y) {
    const uint8_t* p = &sheet.rgba[(size_t(y * zoom + 2) * sheet.width + panel * w + x * zoom + 2) * 4];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  auto raw = [&](uint32_t x, uint32_t y) {
    const uint8_t* p = &sheet.rgba[(size_t(y) * sheet.width + x) * 4];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  auto pixel = [](const Png8& png, uint32_t x, uint32_t y) {
    const uint8_t* p = &png.rgba[(size_t(y) * png.width + x) * 4];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  auto bytes = [](std::array<float, 3> c) {
    return std::array<int, 3>{int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)), int(std::lround(c[2] * 255))};
  };
  const std::array<int, 3> magenta{255, 0, 255};
  // Each panel shows its image; an unchanged pixel is the bottom of the scale, the failing pixels
  // (the largest difference) its top.
  EXPECT_EQ(at(0, 30, 30), pixel(expected, 30, 30));
  EXPECT_EQ(at(0, 21, 10), pixel(expected, 21, 10));
  EXPECT_EQ(at(1, 30, 30), pixel(actual, 30, 30));
  EXPECT_EQ(at(1, 21, 10), pixel(actual, 21, 10));
  EXPECT_EQ(at(2, 30, 30), bytes(viridis(0.0)));
  EXPECT_EQ(at(2, 21, 10), bytes(viridis(1.0)));
  // The box around pixels (20..23, 10): output pixels 79..96 across, 39..44 down, magenta in each panel.
  for (uint32_t panel = 0; panel < 3; ++panel) {
    SCOPED_TRACE(panel);
    EXPECT_EQ(raw(panel * w + 79, 39), magenta);
    EXPECT_EQ(raw(panel * w + 96, 44), magenta);
    EXPECT_EQ(raw(panel * w + 88, 44), magenta);
    EXPECT_EQ(raw(panel * w + 79, 41), magenta);
    EXPECT_NE(raw(panel * w + 88, 46), magenta);
    EXPECT_NE(raw(panel * w + 98, 41), magenta);
  }
}

// "Max error 0.0235294 @ (20, 10, G)  values are a, b, c, d vs e, f, g, h": the position, channel
// and numbers, from idiff's or our output (idiff has "Max error  = ").
struct WorstLine {
  bool found = false;
  double error = 0;
  int x = -1, y = -1;
  std::string channel;
  std::vector<double> values;
};

WorstLine parseWorstLine(const std::string& output) {
  WorstLine w;
  std::smatch m;
  if (!std::regex_search(output, m,
                         std::regex(R"(Max error\s+=?\s*([0-9.e+-]+) @ \((\d+), (\d+), (\w)\)\s+values are ([^\n]*))")))
    return w;
  w.found = true;
  w.error = std::stod(m[1]);
  w.x = std::stoi(m[2]);
  w.y = std::stoi(m[3]);
  w.channel = m[4];
  std::string values = m[5];
  std::regex number(R"([0-9.e+-]+)");
  for (auto it = std::sregex_iterator(values.begin(), values.end(), number); it != std::sregex_iterator(); ++it)
    w.values.push_back(std::stod((*it)[0]));
  return w;
}

TEST_F(CheckTest, TheWorstPixelIsPrintedWithIdiffsNumbers) {
  if (std::system("idiff --help > /dev/null 2>&1") != 0) GTEST_SKIP() << "idiff (openimageio-tools) is not installed";
  Png8 png = readPng8(golden("hw-nearest"));
  for (size_t p = 0; p < 10; ++p) png.rgba[p * 4 + 2] = uint8_t(std::clamp(png.rgba[p * 4 + 2] + 9, 0, 255));
  const size_t worst = 10 * 64 + 20;  // (20, 10), green, the one largest difference
  png.rgba[worst * 4 + 1] =
      uint8_t(png.rgba[worst * 4 + 1] > 128 ? png.rgba[worst * 4 + 1] - 77 : png.rgba[worst * 4 + 1] + 77);
  writePngRgba8(golden("hw-nearest"), png.width, png.height, png.rgba);
  auto r = check();
  ASSERT_EQ(r.exit_code, 1) << r.output;
  WorstLine ours = parseWorstLine(r.output);
  ASSERT_TRUE(ours.found) << r.output;
  std::string command = "idiff -v '" + golden("hw-nearest").string() + "' '" +
                        (dir_ / "out" / "board-hw-nearest-actual.png").string() + "' 2>&1";
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_TRUE(pipe);
  char buffer[1024];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
  ::pclose(pipe);
  WorstLine theirs = parseWorstLine(output);
  ASSERT_TRUE(theirs.found) << output;
  EXPECT_EQ(ours.x, 20);
  EXPECT_EQ(ours.y, 10);
  EXPECT_EQ(ours.channel, "G");
  EXPECT_EQ(ours.x, theirs.x);
  EXPECT_EQ(ours.y, theirs.y);
  EXPECT_EQ(ours.channel, theirs.channel);
  EXPECT_NEAR(ours.error, 77.0 / 255.0, 1e-6);
  EXPECT_NEAR(ours.error, theirs.error, 1e-6);
  ASSERT_EQ(ours.values.size(), 8u) << r.output;
  ASSERT_EQ(theirs.values.size(), 8u) << output;
  for (size_t i = 0; i < 8; ++i) EXPECT_NEAR(ours.values[i], theirs.values[i], 1e-6) << i;
}

TEST_F(CheckTest, TheIndexPageListsEveryFailureAndLinksOnlyFilesBesideIt) {
  perturb("hw-nearest", 64 * 48, 40);
  perturb("hw-trilinear", 10, 30);
  auto r = check();
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const fs::path out = dir_ / "out";
  EXPECT_NE(r.output.find((out / "index.html").string()), std::string::npos) << r.output;
  const std::string html = readFile(out / "index.html");
  for (const char* mode : {"hw-nearest", "hw-trilinear"}) {
    EXPECT_NE(html.find(std::string("id=\"board-") + mode + "\""), std::string::npos) << mode;
    EXPECT_NE(html.find(std::string("src=\"board-") + mode + "-side-by-side.png\""), std::string::npos) << mode;
    EXPECT_NE(html.find(std::string("board-") + mode + "-actual.png"), std::string::npos) << mode;
    EXPECT_NE(html.find(std::string("board-") + mode + "-expected.png"), std::string::npos) << mode;
  }
  EXPECT_NE(html.find("Max error"), std::string::npos);
  // Every link and picture is a file in the same folder or a section of the page: the folder can be
  // reviewed on its own.
  std::regex link(R"re((?:href|src)="([^"]*)")re");
  size_t links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator(); ++it, ++links) {
    std::string target = (*it)[1];
    if (target[0] == '#') {
      EXPECT_NE(html.find("id=\"" + target.substr(1) + "\""), std::string::npos) << target;
      continue;
    }
    EXPECT_EQ(target.find('/'), std::string::npos) << target;
    EXPECT_TRUE(fs::is_regular_file(out / target)) << target;
  }
  EXPECT_NE(html.find("left: <b>expected</b>"), std::string::npos) << "which side is which";
  EXPECT_NE(html.find(" --update</code>"), std::string::npos) << "the command that approves the images";
  EXPECT_GE(links, 2u * 5) << html;
  EXPECT_EQ(html.find("http"), std::string::npos) << "nothing from the network";
  // Fixed: the next run removes the failure's files, and its index and count are its own.
  ASSERT_EQ(check("--update").exit_code, 0);
  perturb("hw-trilinear", 10, 30);
  auto one = check();
  ASSERT_EQ(one.exit_code, 1);
  EXPECT_NE(one.output.find("1 failure(s) and 0 warning(s) in this run"), std::string::npos) << one.output;
  EXPECT_FALSE(fs::exists(out / "board-hw-nearest-side-by-side.png"));
  EXPECT_FALSE(fs::exists(out / ("board-hw-nearest" + std::string(kFailureRecordSuffix))));
  EXPECT_EQ(readFile(out / "index.html").find("id=\"board-hw-nearest\""), std::string::npos);
  ASSERT_EQ(check("--update").exit_code, 0);
  auto none = check();
  ASSERT_EQ(none.exit_code, 0);
  EXPECT_EQ(none.output.find("failure(s)"), std::string::npos) << none.output;
  EXPECT_NE(readFile(out / "index.html").find("2 result(s), 0 failure(s), 0 warning(s)"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "board-hw-trilinear-side-by-side.png"));
}

TEST_F(CheckTest, AMistypedGoldenFolderIsBadInputInOneLine) {
  auto run = [&](const fs::path& golden) {
    return runCli("check " + quoted(scene_) + " --golden " + quoted(golden) + " -o " + quoted(dir_ / "out2"));
  };
  for (const fs::path& golden : {dir_ / "golde", dir_ / "golden" / "board", dir_.path()}) {
    SCOPED_TRACE(golden.string());
    auto r = run(golden);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(golden.string() + ": --golden: "), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    EXPECT_EQ(r.output.find("NO GOLDEN"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out2")) << "nothing is written on bad input";
  }
  EXPECT_NE(run(dir_ / "golde").output.find("no such folder"), std::string::npos);
  // One scene among several without goldens yet is still a failure to approve, not bad input.
  fs::copy_file(scene_, dir_ / "other.json");
  auto r = runCli("check " + quoted(scene_) + " " + quoted(dir_ / "other.json") + " --golden " +
                  quoted(dir_ / "golden") + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("NO GOLDEN"), std::string::npos) << r.output;
}

// A golden that is a symbolic link to a picture outside --golden (a committed link to a photo
// elsewhere): --update refuses before it renders or approves anything, and the picture keeps its
// bytes. A link that stays inside the folder is written through, as before.
TEST_F(CheckTest, UpdateNeverWritesThroughALinkThatLeavesTheGoldenFolder) {
  const fs::path outside = dir_ / "photo.png";
  fs::copy_file(golden("hw-trilinear"), outside);
  const std::string photo = readFile(outside);
  fs::remove(golden("hw-trilinear"));
  fs::create_symlink(outside, golden("hw-trilinear"));
  perturb("hw-nearest", 10, 40);  // an approval would change it
  const std::string perturbed = readFile(golden("hw-nearest"));
  auto r = check("--update");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(golden("hw-trilinear").string() + ": leads to " + fs::weakly_canonical(outside).string() +
                          " (a symbolic link), outside the golden folder"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(readFile(outside), photo);
  EXPECT_EQ(readFile(golden("hw-nearest")), perturbed) << "a golden was approved before the refusal";

  const fs::path shared = dir_ / "golden" / "shared.png";
  fs::rename(outside, shared);
  fs::remove(golden("hw-trilinear"));
  fs::create_symlink(shared, golden("hw-trilinear"));
  r = check("--update");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(golden("hw-trilinear")));
  EXPECT_NE(readFile(golden("hw-nearest")), perturbed);
}

// Two --update runs at once on one golden folder: the second (here, this process holds the lock
// the first would) is exit 2 and writes nothing; once the lock is released, --update runs.
TEST_F(CheckTest, TwoUpdatesAtOnceOnOneGoldenFolderRefuseTheSecond) {
  perturb("hw-nearest", 10, 40);
  const std::string perturbed = readFile(golden("hw-nearest"));
  const int fd = ::open((dir_ / "golden").c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  auto r = check("--update");
  ::close(fd);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "golden").string() +
                          ": another texfilter check --update is approving goldens in this folder; run one at a time"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(readFile(golden("hw-nearest")), perturbed);
  r = check("--update");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(readFile(golden("hw-nearest")), perturbed);
}

TEST_F(CheckTest, TheJsonReportAndTheImagesRecordHowTheyWereMade) {
  perturb("hw-trilinear", 64 * 48, 30);
  const fs::path json = dir_ / "report.json";
  auto r = check("--write-actual --json " + quoted(json));
  ASSERT_EQ(r.exit_code, 1) << r.output;
  nlohmann::json report = nlohmann::json::parse(readFile(json));
  EXPECT_EQ(report.at("format_version"), 1);
  const auto& run = report.at("run");
  const std::string command = run.at("command");
  auto q = [](const fs::path& p) { return shellQuoted(p.string()); };
  EXPECT_EQ(command, std::string(TEXFILTER_CLI) + " check " + q(scene_) + " --golden " + q(dir_ / "golden") + " -o " +
                         q(dir_ / "out") + " --write-actual --json " + q(json))
      << "the command line as given, quoted where a shell needs it";
  EXPECT_EQ(run.at("version"), TEXFILTER_VERSION);
  EXPECT_FALSE(run.at("git_commit").get<std::string>().empty());
  EXPECT_NE(run.at("driver").get<std::string>().find("Vulkan 1."), std::string::npos) << run.dump();
  EXPECT_TRUE(std::regex_match(run.at("date").get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  const std::string device = run.at("device");
  EXPECT_FALSE(device.empty());
  ASSERT_EQ(report.at("results").size(), 2u);
  for (const auto& result : report.at("results")) {
    EXPECT_TRUE(result.at("fraction").is_number());
    EXPECT_TRUE(result.at("max_difference").is_number_integer());
  }
  // The images say what they show and what made them (OpenImageIO reads the PNG text chunks).
  for (const char* file :
       {"board-hw-trilinear-actual.png", "board-hw-trilinear-side-by-side.png", "board-hw-nearest.png"}) {
    SCOPED_TRACE(file);
    auto in = OIIO::ImageInput::open((dir_ / "out" / file).string());
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    const std::string software = spec.get_string_attribute("Software");
    const std::string prefix = std::string("texfilter ") + TEXFILTER_VERSION + " (";
    EXPECT_EQ(software.substr(0, prefix.size()), prefix);
    EXPECT_EQ(spec.get_string_attribute("texfilter:scene"), "board");
    EXPECT_EQ(spec.get_string_attribute("texfilter:mode"),
              std::string(file).find("nearest") != std::string::npos ? "hw-nearest" : "hw-trilinear");
    EXPECT_EQ(spec.get_string_attribute("texfilter:device"), device);
    EXPECT_EQ(spec.get_string_attribute("texfilter:command"), command);
  }
  // The failure record beside the pictures carries the same conventions.
  nlohmann::json record = nlohmann::json::parse(readFile(dir_ / "out" / "board-hw-trilinear-failure.json"));
  EXPECT_EQ(record.at("format_version"), 1);
  EXPECT_EQ(record.at("run").at("command"), command);
  EXPECT_EQ(record.at("kind"), "fail");
}

TEST_F(CheckTest, JsonAndJunitListEveryResultPassWarnFailMissingAndStale) {
  // The scene lists hw-nearest and hw-trilinear: one golden off by a little everywhere (warn), one
  // with a 3x3 patch (fail), and a stale golden; then hw-nearest's golden goes missing.
  perturb("hw-nearest", 64 * 48, 2);
  Png8 png = readPng8(golden("hw-trilinear"));
  for (uint32_t y = 20; y < 23; ++y)
    for (uint32_t x = 30; x < 33; ++x) png.rgba[(y * 64 + x) * 4 + 2] ^= 0x80;
  writePngRgba8(golden("hw-trilinear"), png.width, png.height, png.rgba);
  fs::copy_file(golden("hw-trilinear"), golden("hw-bilinear"));
  dir_.write("golden/board/tolerance.json", R"({"max_fraction_beyond": 0.01})");  // 9 of 3072 pixels are within
  const fs::path json = dir_ / "report.json", junit = dir_ / "report.xml";
  auto r = check("--json " + quoted(json) + " --junit " + quoted(junit));
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(hw-nearest +2 +0 +0\.0000% +0 +0  WARN)"))) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(hw-bilinear +- +- +- +- +-  STALE)")))
      << "no zeros where nothing was compared: " << r.output;
  EXPECT_NE(r.output.find("3 result(s): 0 pass, 1 warn, 2 fail"), std::string::npos) << r.output;
  nlohmann::json report = nlohmann::json::parse(readFile(json));
  EXPECT_EQ(report.at("summary").at("failures"), 2);
  EXPECT_EQ(report.at("summary").at("warnings"), 1);
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : report.at("results")) rows[row.at("mode")] = row;
  ASSERT_EQ(rows.size(), 3u) << report.dump(2);
  EXPECT_EQ(rows["hw-nearest"].at("verdict"), "warn");
  EXPECT_EQ(rows["hw-nearest"].at("pass"), true);
  EXPECT_EQ(rows["hw-trilinear"].at("verdict"), "fail");
  EXPECT_EQ(rows["hw-trilinear"].at("fails").at("block"), true);
  EXPECT_EQ(rows["hw-trilinear"].at("fails").at("fraction"), false);
  EXPECT_EQ(rows["hw-trilinear"].at("first_block").at("x"), 30);
  EXPECT_EQ(rows["hw-bilinear"].at("verdict"), "stale_golden");
  EXPECT_TRUE(rows["hw-bilinear"].at("max_difference").is_null());
  EXPECT_TRUE(rows["hw-bilinear"].at("non_finite_pixels").is_null());
  EXPECT_EQ(rows["hw-nearest"].at("out_of_range_pixels"), 0);
  EXPECT_EQ(nlohmann::json::parse(readFile(dir_ / "out" / kCheckRunFile)).at("results"), report.at("results"))
      << "the output folder's report is --json's";

  nlohmann::json x = readJunit(junit);
  ASSERT_FALSE(x.contains("error")) << x.dump();
  EXPECT_EQ(x.at("tests"), 3);
  EXPECT_EQ(x.at("failures"), 2);
  ASSERT_EQ(x.at("suites").size(), 1u);
  const auto& suite = x.at("suites")[0];
  EXPECT_EQ(suite.at("name"), "board");
  std::map<std::string, nlohmann::json> cases;
  for (const auto& c : suite.at("cases")) cases[c.at("name")] = c;
  EXPECT_TRUE(cases.at("hw-nearest").at("results").empty());
  EXPECT_NE(cases.at("hw-nearest").at("out").get<std::string>().find("warning: "), std::string::npos);
  const auto& fail = cases.at("hw-trilinear").at("results");
  ASSERT_EQ(fail.size(), 1u);
  EXPECT_EQ(fail[0].at("kind"), "Failure");
  EXPECT_EQ(fail[0].at("type"), "fail");
  const std::string message = fail[0].at("message");
  EXPECT_NE(message.find("a 3x3 patch at (30, 20)"), std::string::npos) << message;
  EXPECT_NE(message.find("; Max error "), std::string::npos) << "the worst pixel: " << message;
  EXPECT_NE(message.find("; see " + (dir_ / "out" / "board-hw-trilinear-side-by-side.png").string()), std::string::npos)
      << message;
  const std::string text = fail[0].at("text");
  EXPECT_NE(text.find("Max error"), std::string::npos) << text;
  EXPECT_NE(text.find((dir_ / "out" / "board-hw-trilinear-side-by-side.png").string()), std::string::npos) << text;
  EXPECT_EQ(cases.at("hw-bilinear").at("results")[0].at("type"), "stale_golden");

  fs::remove(golden("hw-nearest"));
  r = check("--junit " + quoted(junit));
  x = readJunit(junit);
  ASSERT_FALSE(x.contains("error")) << x.dump();
  cases.clear();
  for (const auto& c : x.at("suites")[0].at("cases")) cases[c.at("name")] = c;
  EXPECT_EQ(cases.at("hw-nearest").at("results")[0].at("type"), "no_golden");
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(hw-nearest +- +- +- +0 +0  NO GOLDEN)"))) << r.output;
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
