// The viewer: orbit-camera maths without a display, then `texfilter view` under an Xvfb started
// by the test (it fails, not skips, when no X server can be started): frames with zero validation
// messages, resizes, every comparison key (checked through screenshots), the mode names drawn
// into the image (both halves in split screen), hot reload with the error shown in the window
// (border and error box, read back from Xvfb's framebuffer file), and the exit codes without a
// display or with a bad scene.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include <glm/glm.hpp>

#include "child_process.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "view/compositor.h"
#include "view/orbit_camera.h"
#include "view_types.h"
#include "vk/image_readback.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// ---------------------------------------------------------------------------------------------
// OrbitCamera

TEST(OrbitCamera, OrbitKeepsTheDistanceAndStopsShortOfThePole) {
  CameraDesc desc;
  desc.position = {0, 1, 3};
  desc.target = {0, 0, 0};
  OrbitCamera camera(desc);
  float distance = glm::length(desc.position);
  camera.orbit(100, 0);
  EXPECT_NEAR(glm::length(camera.camera().position), distance, 1e-4);
  EXPECT_NEAR(camera.camera().position.y, 1.0f, 1e-4) << "a horizontal drag keeps the height";
  EXPECT_LT(camera.camera().position.x, 0.0f) << "dragging right moves the camera left: the scene follows the mouse";
  camera.orbit(0, 10000);  // far past the top
  glm::vec3 offset = glm::normalize(camera.camera().position - camera.camera().target);
  EXPECT_GT(offset.y, 0.99f);
  EXPECT_LT(offset.y, 1.0f) << "never exactly at the pole, where the view would flip";
  EXPECT_NEAR(glm::length(camera.camera().position), distance, 1e-3);
}

TEST(OrbitCamera, DollyScalesTheDistanceWithinNearAndFar) {
  CameraDesc desc;
  desc.position = {0, 0, 10};
  desc.near_plane = 0.1f;
  desc.far_plane = 50.0f;
  OrbitCamera camera(desc);
  camera.dolly(1);
  EXPECT_NEAR(camera.camera().position.z, 9.0f, 1e-4);
  camera.dolly(-1000);
  EXPECT_NEAR(camera.camera().position.z, 25.0f, 1e-3);
  camera.dolly(1000);
  EXPECT_NEAR(camera.camera().position.z, 0.2f, 1e-4);
}

// ---------------------------------------------------------------------------------------------
// Compositor: split and difference of two renderer draws, read back as floats

class CompositorTest : public VulkanTest {};

TEST_F(CompositorTest, SplitTakesEachHalfAndDifferenceIsTheAmplifiedAbsoluteDifference) {
  auto root = nlohmann::json::parse(R"({
    "image": {"width": 40, "height": 30},
    "camera": {"position": [0, 0.5, 2], "target": [0, 0, -3]},
    "textures": {"t": {"type": "procedural", "pattern": "checkerboard", "size": [64, 64], "cells": 16}},
    "objects": [{"shape": "plane", "texture": "t", "transform": {"scale": [6, 1, 6]}}],
    "filters": ["hw-nearest", "hw-trilinear"]})");
  SceneDesc scene = parseScene(root, "compose.json");
  std::vector<FilterMode> modes = {*parseFilterMode("hw-nearest"), *parseFilterMode("hw-trilinear")};
  SceneRenderer renderer(device(), shaders(), scene, modes);
  RenderedImage a = renderer.render(modes[0]);
  RenderedImage b = renderer.render(modes[1]);
  Compositor compositor(device(), shaders());
  compositor.resize(40, 30);
  compositor.prepare();
  auto compose = [&](uint32_t mode, float gain) {
    device().submitAndWait([&](VkCommandBuffer cmd) {
      renderer.recordDraw(cmd, modes[0]);
      compositor.recordCapture(cmd, renderer.colorTarget(), false);
      renderer.recordDraw(cmd, modes[1]);
      compositor.recordCapture(cmd, renderer.colorTarget(), true);
      compositor.recordCompose(cmd, mode, gain);
    });
    auto bytes = readImageLevel(device(), compositor.output(), 0, 16, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    std::vector<float> rgba(bytes.size() / 4);
    std::memcpy(rgba.data(), bytes.data(), bytes.size());
    return rgba;
  };
  ASSERT_NE(a.rgba, b.rgba);
  auto split = compose(COMPOSE_SPLIT, 1.0f);
  auto diff = compose(COMPOSE_DIFFERENCE, 5.0f);
  for (uint32_t y = 0; y < 30; ++y)
    for (uint32_t x = 0; x < 40; ++x)
      for (int c = 0; c < 3; ++c) {
        size_t i = (size_t(y) * 40 + x) * 4 + c;
        if (x < 20) EXPECT_EQ(split[i], a.rgba[i]) << x << "," << y;
        if (x > 20) EXPECT_EQ(split[i], b.rgba[i]) << x << "," << y;
        EXPECT_FLOAT_EQ(diff[i], std::abs(a.rgba[i] - b.rgba[i]) * 5.0f) << x << "," << y;
      }
}

// ---------------------------------------------------------------------------------------------
// texfilter view under Xvfb

const char* kViewerScene = R"({
  "image": {"width": 96, "height": 64},
  "camera": {"position": [0, 0.6, 2.5], "target": [0, 0, -2]},
  "background": [0.1, 0.1, 0.2],
  "textures": {"checker": {"type": "procedural", "pattern": "checkerboard", "size": [128, 128], "cells": 16}},
  "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": [8, 1, 8]}, "uv_scale": [4, 4]}],
  "filters": ["trilinear", "hw-bilinear"]
})";

struct Rgb8Image {
  int width = 0, height = 0, channels = 0;
  std::vector<uint8_t> pixels;
  const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
};

Rgb8Image readPng(const fs::path& path) {
  Rgb8Image image;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return image;
  image.width = in->spec().width;
  image.height = in->spec().height;
  image.channels = in->spec().nchannels;
  image.pixels.resize(size_t(image.width) * image.height * image.channels);
  in->read_image(0, 0, 0, image.channels, OIIO::TypeDesc::UINT8, image.pixels.data());
  return image;
}

// Xvfb -fbdir keeps the screen in an XWD file: a big-endian header, a colour map, then pixels.
// Counts the screen's pixels for which `match(r, g, b)` holds.
size_t countPixels(const fs::path& xwd, const std::function<bool(int, int, int)>& match) {
  std::ifstream in(xwd, std::ios::binary);
  std::vector<uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() < 100) return 0;
  auto field = [&](int i) {
    const uint8_t* p = &data[size_t(i) * 4];
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
  };
  uint32_t header = field(0), width = field(4), height = field(5), bpp = field(11), bpl = field(12), colors = field(19);
  if (bpp != 32) return 0;
  size_t offset = header + size_t(colors) * 12;
  size_t count = 0;
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      size_t at = offset + size_t(y) * bpl + size_t(x) * 4;
      if (at + 3 >= data.size()) return count;
      uint8_t b = data[at], g = data[at + 1], r = data[at + 2];  // little-endian BGRX
      if (match(r, g, b)) ++count;
    }
  return count;
}

bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

// The viewer's border: red while something fails to load, dark grey (linear 0.02) otherwise.
size_t countErrorRedPixels(const fs::path& xwd) {
  return countPixels(xwd, [](int r, int g, int b) { return r > 150 && g < 40 && b < 40; });
}
size_t countGreyBorderPixels(const fs::path& xwd) {
  return countPixels(xwd, [](int r, int g, int b) { return r == g && g == b && r > 30 && r < 50; });
}

// The label boxes (mode names) cover the top rows of the image: 3 pixels in, a 12-pixel glyph
// row and the box's padding.
constexpr int kLabelRows = 17;

// Where a label's text is in an image's top rows between x0 and x1: its white pixels (the image
// under the box is darkened to a fifth, no brighter than sRGB 124).
std::vector<bool> labelInk(const Rgb8Image& image, int x0, int x1) {
  std::vector<bool> ink;
  for (int y = 0; y < kLabelRows; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = image.at(x, y);
      ink.push_back(p[0] > 230 && p[1] > 230 && p[2] > 230);
    }
  return ink;
}
size_t inkCount(const std::vector<bool>& ink) { return size_t(std::count(ink.begin(), ink.end(), true)); }

// The error box of a failed reload: opaque dark red (linear 0.25: sRGB 137, or 64 unencoded).
size_t countErrorBoxPixels(const fs::path& xwd) {
  return countPixels(xwd, [](int r, int g, int b) { return r >= 50 && r <= 145 && g < 12 && b < 12; });
}

class ViewerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // CI installs xvfb (tools/deps.sh); without it this test must fail, not skip.
    const char* candidates[] = {"/usr/bin/Xvfb", "/usr/local/bin/Xvfb"};
    std::string xvfb;
    for (const char* c : candidates)
      if (::access(c, X_OK) == 0) xvfb = c;
    ASSERT_FALSE(xvfb.empty()) << "Xvfb is not installed; tools/deps.sh installs it (package xvfb)";
    fs::create_directories(dir_ / "fb");
    xvfb_ =
        std::make_unique<ChildProcess>(std::vector<std::string>{xvfb, "-displayfd", "3", "-screen", "0", "800x600x24",
                                                                "-nolisten", "tcp", "-fbdir", (dir_ / "fb").string()},
                                       std::vector<std::string>{}, 3);
    auto number = xvfb_->readExtraLine(20s);
    ASSERT_TRUE(number && !number->empty()) << "Xvfb did not start: " << xvfb_->output();
    display_ = ":" + *number;
    scene_ = dir_.write("scene.json", kViewerScene);
    fs::copy(TEXFILTER_SOURCE_DIR "/shaders", dir_ / "shaders", fs::copy_options::recursive);
  }
  void TearDown() override {
    if (xvfb_) xvfb_->terminate(5s);
  }

  std::unique_ptr<ChildProcess> startView(const std::string& extra) {
    std::vector<std::string> argv = {TEXFILTER_CLI, "view", scene_.string(), "--shader-dir",
                                     (dir_ / "shaders").string()};
    std::istringstream more(extra);
    for (std::string a; more >> a;) argv.push_back(a);
    return std::make_unique<ChildProcess>(argv,
                                          std::vector<std::string>{"DISPLAY=" + display_, "TEXFILTER_VALIDATE=1"});
  }
  // Runs to completion; returns the exit code.
  int runView(const std::string& extra, std::string* output, std::chrono::seconds timeout = 120s) {
    auto child = startView(extra);
    int code = child->wait(timeout);
    *output = child->output();
    return code;
  }
  // The screenshots the keys c,t,c,s,c (and d,c after them, with `difference`) take of the scene's
  // trilinear mode: the custom mode, its hardware twin, the split and the difference, each 96 wide.
  struct Screenshots {
    Rgb8Image custom, hardware, split, diff;
  };
  static void readScreenshots(const fs::path& shots, bool difference, const std::string& output, Screenshots& s) {
    s.custom = readPng(shots / "scene-trilinear-1.png");
    s.hardware = readPng(shots / "scene-hw-trilinear-2.png");
    s.split = readPng(shots / "scene-split-hw-trilinear-3.png");
    ASSERT_EQ(s.custom.width, 96) << output;
    ASSERT_EQ(s.hardware.width, 96) << output;
    ASSERT_EQ(s.split.width, 96) << output;
    if (!difference) return;
    s.diff = readPng(shots / "scene-diff-hw-trilinear-4.png");
    ASSERT_EQ(s.diff.width, 96) << output;
  }

  TempDir dir_;
  std::unique_ptr<ChildProcess> xvfb_;
  std::string display_;
  fs::path scene_;
};

TEST_F(ViewerTest, ThirtyFramesWithoutValidationMessages) {
  std::string output;
  ASSERT_EQ(runView("--frames 30", &output), 0) << output;
  EXPECT_NE(output.find("view: 30 frames presented"), std::string::npos) << output;
  EXPECT_EQ(output.find("validation:"), std::string::npos) << output;
}

TEST_F(ViewerTest, ResizingRecreatesTheSwapchainWithoutCrashing) {
  std::string output;
  ASSERT_EQ(runView("--frames 40 --resize-test --keys right,s,d", &output), 0) << output;
  EXPECT_EQ(output.find("validation:"), std::string::npos) << output;
  auto at = output.find(" swapchain creations");
  ASSERT_NE(at, std::string::npos) << output;
  size_t start = output.rfind(' ', at - 1) + 1;
  int creations = std::stoi(output.substr(start, at - start));
  EXPECT_GE(creations, 4) << "the window was resized several times: " << output;
}

TEST_F(ViewerTest, KeysSwitchTwinSplitAndDifferenceAndScreenshotsShowThem) {
  std::string output;
  fs::path shots = dir_ / "shots";
  // trilinear, hw-trilinear (T), split (S), difference (D); a screenshot (C) of each.
  ASSERT_EQ(runView("--frames 12 --screenshot-dir " + shots.string() + " --keys c,t,c,s,c,d,c,p,+,-,r,h", &output), 0)
      << output;
  EXPECT_EQ(output.find("validation:"), std::string::npos) << output;
  EXPECT_NE(output.find("Keys:"), std::string::npos) << "H prints the keys";
  Screenshots s;
  ASSERT_NO_FATAL_FAILURE(readScreenshots(shots, true, output, s));
  const Rgb8Image &custom = s.custom, &hardware = s.hardware, &split = s.split, &diff = s.diff;
  EXPECT_NE(custom.pixels, hardware.pixels) << "a custom mode and its hardware twin differ somewhere";
  for (int y = kLabelRows; y < 64; ++y)  // the labels above differ (ScreenshotsAreLabelled...)
    for (int x = 0; x < 96; ++x) {
      const uint8_t* expected = x < 48 ? custom.at(x, y) : hardware.at(x, y);
      if (x != 48) {
        for (int c = 0; c < 3; ++c) ASSERT_EQ(split.at(x, y)[c], expected[c]) << "split at " << x << "," << y;
      }
    }
  // The difference image (exact values: CompositorTest) of two modes that nearly agree is dark.
  EXPECT_NE(diff.pixels, custom.pixels);
  double sum = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x) sum += diff.at(x, y)[0] + diff.at(x, y)[1] + diff.at(x, y)[2];
  EXPECT_LT(sum / (96 * 64 * 3), 64.0);
  EXPECT_GT(split.at(48, 32)[0], 200) << "the divider";
}

TEST_F(ViewerTest, ScreenshotsAreLabelledWithTheModeNamesInBothHalvesOfTheSplit) {
  std::string output;
  fs::path shots = dir_ / "shots";
  ASSERT_EQ(runView("--frames 8 --screenshot-dir " + shots.string() + " --keys c,t,c,s,c", &output), 0) << output;
  Screenshots s;
  ASSERT_NO_FATAL_FAILURE(readScreenshots(shots, false, output, s));
  const Rgb8Image &custom = s.custom, &hardware = s.hardware, &split = s.split;
  std::vector<bool> custom_ink = labelInk(custom, 0, 96), hardware_ink = labelInk(hardware, 0, 96);
  EXPECT_GE(inkCount(custom_ink), 30u) << "'trilinear' is written in the top left";
  EXPECT_GE(inkCount(hardware_ink), 30u);
  EXPECT_NE(custom_ink, hardware_ink) << "another mode, another text";
  // Below the labels the image has no white: the sky and a checker seen from afar.
  Rgb8Image below = custom;
  below.pixels.erase(below.pixels.begin(), below.pixels.begin() + size_t(kLabelRows) * 96 * below.channels);
  below.height -= kLabelRows;
  EXPECT_LT(inkCount(labelInk(below, 0, 96)), inkCount(custom_ink)) << "the white in the label is its text";
  // Split: each half has its own label, the custom one's as in the custom mode's screenshot.
  std::vector<bool> left = labelInk(split, 0, 48), right = labelInk(split, 49, 96);
  EXPECT_GE(inkCount(left), 20u);
  EXPECT_GE(inkCount(right), 20u);
  EXPECT_EQ(left, labelInk(custom, 0, 48)) << "the left half reads 'trilinear', cut at the divider";
  std::vector<bool> hw_from_left = labelInk(hardware, 0, 47);
  std::vector<bool> right_from_start = labelInk(split, 49, 96);
  EXPECT_EQ(right_from_start, hw_from_left) << "the right half reads 'hw-trilinear' from its own left edge";
}

TEST_F(ViewerTest, HotReloadShowsTheErrorInTheWindowAndRecovers) {
  auto child = startView("");
  fs::path frag = dir_ / "shaders/filters/trilinear.frag";
  std::ifstream in(frag);
  std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::path screen = dir_ / "fb/Xvfb_screen0";
  ASSERT_TRUE(eventually([&] { return countGreyBorderPixels(screen) > 100; }, 30s))
      << "the window never showed its border: " << child->output();
  ASSERT_TRUE(child->running()) << child->output();
  EXPECT_EQ(countErrorRedPixels(screen), 0u);
  EXPECT_EQ(countErrorBoxPixels(screen), 0u);

  std::ofstream(frag, std::ios::trunc) << original << "float broken = ;\n";
  int line = int(std::count(original.begin(), original.end(), '\n')) + 1;
  auto error = child->waitForPrefix("reload 1:", 60s);
  ASSERT_TRUE(error) << child->output();
  EXPECT_NE(error->find("trilinear.frag:" + std::to_string(line) + ":"), std::string::npos) << *error;
  EXPECT_TRUE(eventually([&] { return countErrorRedPixels(screen) > 100; }, 60s))
      << "the border turns red while the shader is broken";
  EXPECT_TRUE(eventually([&] { return countErrorBoxPixels(screen) > 400; }, 60s))
      << "the image shows the error in a dark red box";
  EXPECT_TRUE(child->running());

  fs::path temp = frag.parent_path() / ".trilinear.frag.tmp";
  std::ofstream(temp, std::ios::trunc) << original;
  fs::rename(temp, frag);
  auto ok = child->waitForPrefix("reload 2:", 60s);
  ASSERT_TRUE(ok) << child->output();
  EXPECT_NE(ok->find(": ok in"), std::string::npos) << *ok;
  EXPECT_TRUE(eventually([&] { return countErrorRedPixels(screen) == 0; }, 60s)) << "recovered";
  EXPECT_TRUE(eventually([&] { return countErrorBoxPixels(screen) == 0; }, 60s)) << "the error box is gone";
  EXPECT_EQ(child->terminate(), 0) << child->output();
  EXPECT_EQ(child->output().find("validation:"), std::string::npos) << child->output();
}

TEST(ViewerWithoutDisplay, ExitsThreeWithAClearMessageAndTwoForABadScene) {
  TempDir dir;
  auto scene = dir.write("scene.json", kViewerScene);
  CommandResult no_display = runShell(std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + TEXFILTER_CLI + " view '" +
                                      scene.string() + "' --frames 1");
  EXPECT_EQ(no_display.exit_code, 3) << no_display.output;
  EXPECT_NE(no_display.output.find("DISPLAY"), std::string::npos) << no_display.output;
  EXPECT_NE(no_display.output.find("watch"), std::string::npos) << "points to the headless mode: " << no_display.output;

  auto bad = dir.write("bad.json", R"({"image": {"width": 0}})");
  auto r2 = runCli("view '" + bad.string() + "' --frames 1");
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_NE(r2.output.find("image.width"), std::string::npos) << r2.output;
  auto help = runCli("view --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* text : {"--frames", "--resize-test", "--keys", "split screen", "LOD bias", "screenshot", "Escape"})
    EXPECT_NE(help.output.find(text), std::string::npos) << text;
}

}  // namespace
}  // namespace tf::test
