// The pictures and pages of `texfilter bench`: the error picture has a panel per mode at the
// expected place and size with the report's RMSE, the crop strip shows the truth's pixels around
// the window where the modes differ most, --images writes each mode's linear EXR beside its PNG,
// error_vs_time.png is wide and its labels never overlap (outliers off scale), report.html names
// only images that exist and renders in headless Chromium, the summary answers "which filter",
// and the reports record the command line as given.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <regex>
#include <set>

#include "eval/bench_report.h"
#include "eval/bench_summary.h"
#include "eval/golden.h"
#include "eval/image_writer.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

const std::string kScene = R"({
  "image": {"width": 64, "height": 48},
  "camera": {"position": [0, 0.5, 4], "target": [0, 0, -4], "fov_y": 60, "near": 0.05},
  "background": [0.55, 0.7, 0.9],
  "textures": {"checker": {"pattern": "checkerboard", "size": [256, 256], "cells": 8}},
  "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": [20, 1, 20]}, "uv_scale": [20, 20]}],
  "filters": ["hw-nearest", "hw-trilinear", "aniso-16"],
  "bench": {"max_rmse": {"default": 0.5}}})";

struct Exr {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
};

Exr readExr(const fs::path& file) {
  Exr exr;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return exr;
  const OIIO::ImageSpec& spec = in->spec();
  exr.width = spec.width;
  exr.height = spec.height;
  exr.channels = spec.nchannels;
  exr.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, exr.pixels.data())) exr.pixels.clear();
  return exr;
}

// One bench run of a 64x48 scene with --images, shared by the tests that read its outputs.
class BenchPictures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    fs::path scene = dir_->write("checker.json", kScene);
    result_ = new CommandResult(runCli("bench " + scene.string() + " -o " + (*dir_ / "out").string() +
                                       " --runs 1 --images --error-budget 0.09"));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }
  void SetUp() override { ASSERT_EQ(result_->exit_code, 0) << result_->output; }
  static fs::path out() { return *dir_ / "out"; }
  static nlohmann::json report() { return readJson(out() / "report.json"); }
  static nlohmann::json layout() { return readJson(out() / "pictures" / "checker-pictures.json"); }

  static TempDir* dir_;
  static CommandResult* result_;
};
TempDir* BenchPictures::dir_ = nullptr;
CommandResult* BenchPictures::result_ = nullptr;

double luminance(const Png8& png, int x, int y) {
  const uint8_t* p = &png.rgba[(size_t(y) * png.width + x) * 4];
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

TEST_F(BenchPictures, ErrorPictureHasAPanelPerModeWithTheReportsRmse) {
  const nlohmann::json modes = report()["scenes"][0]["modes"];
  const nlohmann::json map = layout()["error_map"];
  ASSERT_EQ(map["panels"].size(), modes.size()) << "one panel per mode (3 GPU modes + 2 CPU peer modes)";
  ASSERT_EQ(modes.size(), 5u);
  Png8 png = readPng8(out() / "pictures" / "checker-error.png");
  EXPECT_EQ(png.width, map["width"].get<uint32_t>());
  EXPECT_EQ(png.height, map["height"].get<uint32_t>());
  std::map<std::string, double> mean_luminance;
  for (size_t i = 0; i < modes.size(); ++i) {
    const auto& panel = map["panels"][i];
    SCOPED_TRACE(panel["mode"].get<std::string>());
    EXPECT_EQ(panel["mode"], modes[i]["mode"]) << "panels in the report's order";
    // 64x48 enlarged 5x (nearest neighbour) to the 360-pixel panel target.
    EXPECT_EQ(panel["w"], 320);
    EXPECT_EQ(panel["h"], 240);
    EXPECT_NEAR(panel["rmse"].get<double>(), modes[i]["rmse"].get<double>(), 1e-5 * modes[i]["rmse"].get<double>())
        << "the error picture is of the images the report scored";
    const int x = panel["x"], y = panel["y"], w = panel["w"], h = panel["h"];
    ASSERT_LE(uint32_t(x + w), png.width);
    ASSERT_LE(uint32_t(y + h), png.height);
    // The sky (top rows) is covered by no object: grey; the plane (bottom) has colour-mapped error.
    const uint8_t* sky = &png.rgba[(size_t(y + 2) * png.width + x + 2) * 4];
    auto grey = [](const uint8_t* c) {  // 0.85 of 255, as matplotlib rounds it
      return std::abs(c[0] - 217) <= 1 && std::abs(c[1] - 217) <= 1 && std::abs(c[2] - 217) <= 1;
    };
    EXPECT_TRUE(grey(sky)) << int(sky[0]) << " " << int(sky[1]) << " " << int(sky[2]);
    const uint8_t* plane = &png.rgba[(size_t(y + h - 3) * png.width + x + 2) * 4];
    EXPECT_FALSE(grey(plane));
    double sum = 0;
    for (int py = y + h / 2; py < y + h; ++py)
      for (int px = x; px < x + w; ++px) sum += luminance(png, px, py);
    mean_luminance[panel["mode"]] = sum / (w * (h - h / 2));
  }
  // viridis gets brighter with the value: nearest's aliasing is far brighter than aniso-16's error.
  EXPECT_GT(mean_luminance["hw-nearest"], mean_luminance["aniso-16"] + 20);
  EXPECT_EQ(layout()["signed_map"]["panels"].size(), modes.size());
  EXPECT_TRUE(fs::exists(out() / "pictures" / "checker-signed.png"));
}

// The window of `size` with the largest spread over the modes of the mean per-pixel error
// (RMS over RGB, covered pixels), recomputed here from the EXRs bench wrote.
double windowSpread(const std::vector<std::vector<double>>& errors, int width, int x0, int y0, int size) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& e : errors) {
    double sum = 0;
    for (int y = y0; y < y0 + size; ++y)
      for (int x = x0; x < x0 + size; ++x) sum += e[size_t(y) * width + x];
    lo = std::min(lo, sum);
    hi = std::max(hi, sum);
  }
  return hi - lo;
}

TEST_F(BenchPictures, CropStripShowsTheTruthAroundTheWindowWhereTheModesDifferMost) {
  const nlohmann::json crops = layout()["crops"];
  const nlohmann::json modes = report()["scenes"][0]["modes"];
  ASSERT_EQ(crops["panels"].size(), modes.size() + 2) << "thumbnail, truth, then each mode";
  Png8 png = readPng8(out() / "pictures" / "checker-crops.png");
  EXPECT_EQ(png.width, crops["width"].get<uint32_t>());
  EXPECT_EQ(png.height, crops["height"].get<uint32_t>());
  const int wx = crops["window"][0], wy = crops["window"][1], size = crops["window"][2], k = crops["scale"];
  EXPECT_EQ(size, 12);  // an eighth of the shorter side, 12 at least
  EXPECT_EQ(k, 21);     // enlarged to the 256-pixel target
  ASSERT_LE(wx + size, 64);
  ASSERT_LE(wy + size, 48);

  // The truth panel holds the reference's pixels, each a k x k block (nearest neighbour).
  Png8 reference = readPng8(out() / "images" / "checker-reference.png");
  const auto& truth = crops["panels"][1];
  EXPECT_EQ(truth["w"], size * k);
  int mismatches = 0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const int px = truth["x"].get<int>() + i * k + k / 2, py = truth["y"].get<int>() + j * k + k / 2;
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(png.rgba[(size_t(py) * png.width + px) * 4 + c]) -
                     int(reference.rgba[(size_t(wy + j) * reference.width + wx + i) * 4 + c])) > 1)
          ++mismatches;
    }
  EXPECT_EQ(mismatches, 0);

  // No other window has a larger spread of the modes' errors.
  Exr ref = readExr(out() / "images" / "checker-reference.exr");
  Exr coverage = readExr(out() / "images" / "checker-coverage.exr");
  ASSERT_EQ(ref.width, 64);
  std::vector<std::vector<double>> errors;
  for (const auto& m : modes) {
    Exr image = readExr(out() / "images" / ("checker-" + m["mode"].get<std::string>() + ".exr"));
    ASSERT_EQ(image.pixels.size(), ref.pixels.size());
    std::vector<double> e(64 * 48, 0.0);
    for (size_t p = 0; p < e.size(); ++p) {
      if (coverage.pixels[p * coverage.channels] < 0.5f) continue;
      double sq = 0;
      for (int c = 0; c < 3; ++c) {
        double d = double(image.pixels[p * image.channels + c]) - ref.pixels[p * ref.channels + c];
        sq += d * d;
      }
      e[p] = std::sqrt(sq / 3);
    }
    errors.push_back(std::move(e));
  }
  const double chosen = windowSpread(errors, 64, wx, wy, size);
  for (int y = 0; y + size <= 48; ++y)
    for (int x = 0; x + size <= 64; ++x)
      ASSERT_LE(windowSpread(errors, 64, x, y, size), chosen + 1e-9) << x << "," << y;
  EXPECT_GT(chosen, 0);
}

TEST_F(BenchPictures, ImagesWritesEachModesLinearExrBesideItsPng) {
  std::vector<std::string> names = {"reference", "reference-K", "coverage"};
  for (const auto& m : report()["scenes"][0]["modes"]) names.push_back(m["mode"]);
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    Exr exr = readExr(out() / "images" / ("checker-" + name + ".exr"));
    ASSERT_EQ(exr.width, 64);
    ASSERT_EQ(exr.height, 48);
    ASSERT_EQ(exr.channels, 4);
    Png8 png = readPng8(out() / "images" / ("checker-" + name + ".png"));
    EXPECT_EQ(encodeSrgb8(exr.pixels), png.rgba) << "the EXR is the linear image the PNG encodes";
  }
  EXPECT_EQ(report()["images_dir"], "images");
}

TEST_F(BenchPictures, HtmlNamesOnlyImagesThatExistAndRendersInHeadlessChromium) {
  const std::string html = readFile(out() / "report.html");
  std::regex img("<img src=\"([^\"]+)\"");
  std::set<std::string> sources;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    sources.insert((*it)[1]);
  EXPECT_EQ(sources, (std::set<std::string>{"error_vs_time.png", "pictures/checker-error.png",
                                            "pictures/checker-crops.png", "pictures/checker-signed.png"}));
  for (const auto& src : sources) EXPECT_TRUE(fs::is_regular_file(out() / src)) << src;
  EXPECT_EQ(html.find("http://"), std::string::npos) << "nothing from a network";
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_NE(html.find("Which filter should I use?"), std::string::npos);

  // Chromium (tools/deps.sh) draws it; a blank page is a single colour.
  const fs::path shot = *dir_ / "shot.png";
  const std::string command =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--user-data-dir=" +
      (*dir_ / "chromium-profile").string() + " --screenshot=" + shot.string() + " --window-size=1400,2000 file://" +
      (out() / "report.html").string() + " >" + (*dir_ / "chromium.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << readFile(*dir_ / "chromium.log");
  Png8 png = readPng8(shot);
  EXPECT_EQ(png.width, 1400u);
  EXPECT_EQ(png.height, 2000u);
  std::set<uint32_t> colours;
  size_t non_white = 0;
  for (size_t p = 0; p < size_t(png.width) * png.height; ++p) {
    const uint8_t* c = &png.rgba[p * 4];
    colours.insert(uint32_t(c[0]) << 16 | uint32_t(c[1]) << 8 | c[2]);
    non_white += !(c[0] == 255 && c[1] == 255 && c[2] == 255);
  }
  // Text and tables alone give a few hundred antialiasing shades; the error pictures thousands.
  EXPECT_GT(colours.size(), 1000u);
  EXPECT_GT(non_white, size_t(png.width) * png.height / 20);
}

TEST_F(BenchPictures, SummaryNamesTheFastestModeWithinTheBudgetInEveryReport) {
  const nlohmann::json r = report();
  const nlohmann::json& modes = r["scenes"][0]["modes"];
  // The expected choice from the report's own numbers: the fastest with RMSE <= 0.09.
  std::string fastest;
  double fastest_time = INFINITY;
  for (const auto& m : modes)
    if (m["rmse"].get<double>() <= 0.09 && m["time_ms"].get<double>() < fastest_time) {
      fastest = m["mode"];
      fastest_time = m["time_ms"];
    }
  ASSERT_FALSE(fastest.empty()) << "aniso-16 scores about 0.03 here";
  const auto& choice = r["summary"]["fastest_within_budget"][0];
  EXPECT_EQ(r["summary"]["error_budget"], 0.09);
  EXPECT_EQ(choice["mode"], fastest);
  EXPECT_NE(result_->output.find("checker: " + fastest + " ("), std::string::npos) << result_->output;
  EXPECT_NE(readFile(out() / "report.md").find("| checker | " + fastest + " |"), std::string::npos);
  EXPECT_NE(readFile(out() / "report.html").find("<td>" + fastest + "</td>"), std::string::npos);
  int on_frontier = 0;
  for (const auto& c : r["summary"]["pareto_frontier"]) on_frontier += c["frontier_scenes"].get<int>();
  EXPECT_GE(on_frontier, 1);
}

TEST_F(BenchPictures, ReportsRecordTheCommandLineAsGivenVersionDeviceAndDate) {
  EXPECT_EQ(report()["format_version"], 1) << "bench, check and compare share one JSON layout version";
  const nlohmann::json run = report()["run"];
  const std::string command = run["command"];
  for (const char* part : {" bench ", "--runs 1", "--images", "--error-budget 0.09", "checker.json"})
    EXPECT_NE(command.find(part), std::string::npos) << part << " in " << command;
  EXPECT_EQ(run["version"], TEXFILTER_VERSION);
  EXPECT_FALSE(run["git_commit"].get<std::string>().empty());
  EXPECT_FALSE(run["device"].get<std::string>().empty());
  EXPECT_NE(run["driver"].get<std::string>().find("Vulkan 1."), std::string::npos) << run["driver"];
  EXPECT_TRUE(std::regex_match(run["date"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  EXPECT_NE(readFile(out() / "report.md").find("--error-budget 0.09"), std::string::npos);
  EXPECT_NE(readFile(out() / "report.html").find("--error-budget 0.09"), std::string::npos);
}

TEST(BenchPicturesCli, WithoutImagesThePicturesAreDrawnAndNoLinearImagesAreLeft) {
  TempDir dir;
  fs::path scene = dir.write("checker.json", kScene);
  CommandResult r = runCli("bench " + scene.string() + " -o " + (dir / "out").string() +
                           " --runs 1 --no-peer --reference-samples 16");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "pictures" / "checker-error.png"));
  EXPECT_TRUE(fs::exists(dir / "out" / "report.html"));
  EXPECT_FALSE(fs::exists(dir / "out" / "images"));
  for (const auto& entry : fs::directory_iterator(dir / "out"))
    EXPECT_NE(entry.path().filename().string().rfind(".exr-", 0), 0u) << entry.path();

  // Run again where the pictures cannot be drawn: the last run's must not stand in for them.
  std::string command = "TEXFILTER_PLOT_PYTHON=/nonexistent/python3 " + std::string(TEXFILTER_CLI) + " bench " +
                        scene.string() + " -o " + (dir / "out").string() +
                        " --runs 1 --no-peer --reference-samples 16 > " + (dir / "log").string() + " 2>&1";
  int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(dir / "log");
  EXPECT_NE(readFile(dir / "log").find("error pictures skipped"), std::string::npos) << readFile(dir / "log");
  EXPECT_FALSE(fs::exists(dir / "out" / "pictures" / "checker-error.png"));
  EXPECT_TRUE(readJson(dir / "out" / "report.json")["scenes"][0]["pictures"].is_null());
  const std::string html = readFile(dir / "out" / "report.html");
  EXPECT_EQ(html.find("<img"), std::string::npos) << "no plot and no pictures to show";
  EXPECT_NE(html.find("No error pictures for this scene"), std::string::npos);
}

// --focus: the summary says where the mode wins and loses against its baseline, the crops follow
// it, and the focus picture's shares of pixels agree with the linear images (--images).
TEST(BenchPicturesCli, FocusFollowsOneModeAgainstItsBaseline) {
  TempDir dir;
  fs::path scene = dir.write("checker.json", kScene);
  CommandResult r = runCli("bench " + scene.string() + " -o " + (dir / "out").string() +
                           " --runs 1 --no-peer --reference-samples 16 --images --focus aniso-16");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m,
                                std::regex(R"(checker: (wins|loses|more accurate, slower|faster, less )"
                                           R"(accurate|ties) against hw-trilinear: RMSE)")))
      << r.output;
  const nlohmann::json report = readJson(dir / "out" / "report.json");
  EXPECT_EQ(report["focus"]["mode"], "aniso-16");
  EXPECT_EQ(report["scenes"][0]["focus_baseline"], "hw-trilinear");
  ASSERT_EQ(report["summary"]["focus"].size(), 1u);
  EXPECT_EQ(report["summary"]["focus"][0]["verdict"], m[1].str());
  EXPECT_NE(readFile(dir / "out" / "report.md").find("### aniso-16 against its baseline"), std::string::npos);
  EXPECT_NE(readFile(dir / "out" / "report.html").find("checker-focus.png"), std::string::npos);
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no matplotlib: the pictures are not drawn";
  const nlohmann::json layout = readJson(dir / "out" / "pictures" / "checker-pictures.json");
  EXPECT_EQ(layout["crops"]["focus"], "aniso-16");
  ASSERT_TRUE(layout["focus"].is_object()) << layout.dump();
  EXPECT_EQ(layout["focus"]["baseline"], "hw-trilinear");
  // The shares from the images: per pixel, the RMS over R, G, B of each mode's error.
  const Exr truth = readExr(dir / "out" / "images" / "checker-reference.exr");
  const Exr coverage = readExr(dir / "out" / "images" / "checker-coverage.exr");
  const Exr focus = readExr(dir / "out" / "images" / "checker-aniso-16.exr");
  const Exr base = readExr(dir / "out" / "images" / "checker-hw-trilinear.exr");
  ASSERT_FALSE(truth.pixels.empty() || focus.pixels.empty() || base.pixels.empty() || coverage.pixels.empty());
  auto error = [&](const Exr& image, size_t p) {
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = double(image.pixels[p * image.channels + c]) - truth.pixels[p * truth.channels + c];
      sum += d * d;
    }
    return std::sqrt(sum / 3);
  };
  size_t covered = 0, closer = 0, farther = 0;
  for (size_t p = 0; p < size_t(truth.width) * truth.height; ++p) {
    if (coverage.pixels[p * coverage.channels] <= 0.5f) continue;
    ++covered;
    const double d = error(focus, p) - error(base, p);
    closer += d < 0;
    farther += d > 0;
  }
  ASSERT_GT(covered, 0u);
  EXPECT_NEAR(layout["focus"]["closer_fraction"].get<double>(), double(closer) / covered, 1e-9);
  EXPECT_NEAR(layout["focus"]["farther_fraction"].get<double>(), double(farther) / covered, 1e-9);
  EXPECT_GT(closer, 0u);

  r = runCli("bench " + scene.string() + " -o " + (dir / "bad").string() + " --focus anis-16");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--focus: anis-16: no scene lists it; did you mean 'aniso-16'?"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "bad" / "report.json"));
}

TEST(BenchPicturesCli, ErrorBudgetMustBePositive) {
  TempDir dir;
  fs::path scene = dir.write("checker.json", kScene);
  CommandResult r = runCli("bench " + scene.string() + " -o " + (dir / "out").string() + " --error-budget 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--error-budget"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.json"));
}

// A crowded scene (a grid of modes closer together than their labels are long) and an outlier 100x
// the others: the plot is at least 1200 px wide, no two labels overlap as saved (placing them by
// boxes not yet moved to their points overlapped 7 pairs), and the outlier is marked off scale.
TEST(BenchPlot, LabelsNeverOverlapAndOutliersAreMarkedOffScale) {
  TempDir dir;
  nlohmann::json modes = nlohmann::json::array();
  const char* families[] = {"hardware", "custom", "cpu"};
  for (int i = 0; i < 16; ++i)  // a 4x4 grid of points closer together than their labels are long
    modes.push_back({{"mode", "mode-" + std::to_string(i)},
                     {"family", families[i % 3]},
                     {"time_ms", std::pow(1.25, i % 4)},
                     {"rmse", 0.02 * std::pow(1.3, i / 4)},
                     {"max_rmse", 0.05},
                     {"pass", true}});
  modes.push_back({{"mode", "outlier"},
                   {"family", "hardware"},
                   {"time_ms", 1.0},
                   {"rmse", 2.5},
                   {"max_rmse", 0.05},
                   {"pass", false}});
  nlohmann::json scene = {
      {"scene", "crowded"}, {"width", 64}, {"height", 48}, {"modes", modes}, {"reference", {{"k_vs_4k_rmse", 0.001}}}};
  nlohmann::json report = {{"device", "test"}, {"scenes", {scene, scene}}};
  report["scenes"][1]["scene"] = "crowded_with_a_name_long_enough_to_collide_with_its_neighbours_title";
  fs::path json = dir.write("r.json", report.dump());
  const std::string command = std::string(kPlotPython) + " " + TEXFILTER_SOURCE_DIR + "/tools/plot_error_vs_time.py " +
                              json.string() + " " + (dir / "p.png").string() + " " + (dir / "labels.json").string() +
                              " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  Png8 png = readPng8(dir / "p.png");
  EXPECT_GE(png.width, 1200u);
  nlohmann::json labels = readJson(dir / "labels.json");
  ASSERT_EQ(labels["labels"].size(), 2u);
  for (const auto& s : labels["labels"]) {
    ASSERT_EQ(s["labels"].size(), 17u);
    bool outlier_marked = false;
    for (size_t i = 0; i < s["labels"].size(); ++i) {
      const auto& a = s["labels"][i];
      if (a["text"].get<std::string>().find("outlier") == 0)
        outlier_marked = a["text"].get<std::string>().find("off scale") != std::string::npos;
      for (size_t j = i + 1; j < s["labels"].size(); ++j) {
        const auto& b = s["labels"][j];
        const double w = std::min(a["box"][2].get<double>(), b["box"][2].get<double>()) -
                         std::max(a["box"][0].get<double>(), b["box"][0].get<double>());
        const double h = std::min(a["box"][3].get<double>(), b["box"][3].get<double>()) -
                         std::max(a["box"][1].get<double>(), b["box"][1].get<double>());
        EXPECT_FALSE(w > 0 && h > 0) << a["text"] << " overlaps " << b["text"];
      }
    }
    EXPECT_TRUE(outlier_marked);
  }
}

// Names are text, not matplotlib's mathtext: a scene called "a$\qq{$" failed the whole plot
// ("Unknown symbol: \qq") and left the run without its plot and pictures.
TEST(BenchPlot, DollarSignsInNamesAreText) {
  TempDir dir;
  nlohmann::json modes = nlohmann::json::array();
  for (const char* name : {"$x^2$", "mine$\\frac{"})
    modes.push_back({{"mode", name}, {"family", "custom"}, {"time_ms", 1.0}, {"rmse", 0.01}, {"pass", true}});
  nlohmann::json scene = {
      {"scene", "a$\\qq{$"}, {"width", 64}, {"height", 48}, {"modes", modes}, {"reference", {{"k_vs_4k_rmse", 0.001}}}};
  fs::path json = dir.write("r.json", nlohmann::json{{"device", "test"}, {"scenes", {scene}}}.dump());
  const std::string command = std::string(kPlotPython) + " " + TEXFILTER_SOURCE_DIR + "/tools/plot_error_vs_time.py " +
                              json.string() + " " + (dir / "p.png").string() + " " + (dir / "labels.json").string() +
                              " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_GE(readPng8(dir / "p.png").width, 100u);
  const std::string labels = readJson(dir / "labels.json").dump();
  EXPECT_NE(labels.find("$x^2$"), std::string::npos) << labels;
}

ModeResult mode(const std::string& name, double time_ms, double rmse, uint64_t non_finite = 0) {
  ModeResult r;
  r.name = name;
  r.family = ModeFamily::Custom;
  r.gpu_ms = time_ms;
  r.metrics.rmse = rmse;
  r.metrics.non_finite = non_finite;
  return r;
}

// Two modes are ordered by a run only when their runs do not overlap; the table's order (by the
// median) stands, and the warning names the neighbours it does not settle.
TEST(BenchSummary, ModesWhoseRunsOverlapAreNamedAsUncertainlyOrdered) {
  auto mode = [](const char* name, std::vector<double> gpu) {
    ModeResult r;
    r.name = name;
    r.gpu_ms_runs = gpu;
    std::vector<double> sorted = gpu;
    std::sort(sorted.begin(), sorted.end());
    r.gpu_ms = sorted[sorted.size() / 2];
    return r;
  };
  SceneBench s;
  s.modes = {mode("a", {1.0, 1.1, 1.2}), mode("b", {1.15, 1.3, 1.4}), mode("c", {2.0, 2.1, 2.2}),
             mode("d", {2.25, 3.0, 2.3})};
  EXPECT_EQ(s.modes[1].timeRange(), std::make_pair(1.15, 1.4));
  EXPECT_EQ(s.modes[3].timeRange(), std::make_pair(2.25, 3.0));
  auto uncertain = uncertainOrderings(s);
  ASSERT_EQ(uncertain.size(), 1u);  // a and b overlap (1.15 <= 1.2); b-c and c-d do not
  EXPECT_EQ(uncertain[0].first->name, "a");
  EXPECT_EQ(uncertain[0].second->name, "b");
  s.modes[2].gpu_ms_runs = {2.0, 2.1, 2.3};  // now c's slowest run reaches d's fastest
  EXPECT_EQ(uncertainOrderings(s).size(), 2u);
  ModeResult cpu;
  cpu.family = ModeFamily::Cpu;
  cpu.wall_ms_runs = {5.0, 4.0};
  cpu.wall_ms = 4.5;
  EXPECT_EQ(cpu.timeRange(), std::make_pair(4.0, 5.0)) << "the peer's time is its wall clock";
}

TEST(BenchSummary, FrontierCountsAndTheFastestModeWithinTheBudget) {
  SceneBench a;
  a.scene = "a";
  a.modes = {mode("fast", 1, 0.10), mode("mid", 2, 0.03), mode("slow-worse", 3, 0.05), mode("best", 4, 0.01),
             mode("nan", 0.5, 0.001, 7)};
  SceneBench b;
  b.scene = "b";
  b.modes = {mode("fast", 1, 0.30), mode("mid", 2, 0.25), mode("best", 4, 0.20)};
  BenchSummary s = summarizeBench({a, b}, 0.04);
  std::map<std::string, int> frontier;
  for (const auto& c : s.frontier) frontier[c.mode] = c.frontier_scenes;
  EXPECT_EQ(frontier["fast"], 2);
  EXPECT_EQ(frontier["mid"], 2);
  EXPECT_EQ(frontier["best"], 2);
  EXPECT_EQ(frontier["slow-worse"], 0) << "mid is faster and more accurate";
  EXPECT_EQ(frontier["nan"], 0) << "a mode with NaN/Inf pixels takes no part";
  ASSERT_EQ(s.choices.size(), 2u);
  EXPECT_EQ(s.choices[0].mode.value_or(""), "mid");
  EXPECT_DOUBLE_EQ(s.choices[0].rmse, 0.03);
  EXPECT_FALSE(s.choices[1].mode.has_value()) << "no mode of b is within 0.04";
  EXPECT_EQ(s.choices[1].most_accurate, "best");
}

}  // namespace
}  // namespace tf::test
