// `texfilter bench`: the report has every mode with finite numbers and writes md/json (and the
// plot when matplotlib is there, a note when not); OpenImageIO's trilinear scores close to the
// hardware's; the stress suite at a small size has no NaN/Inf pixels and meets every bound its
// scenes state; the scene's `bench` field parses and rejects what it should.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "eval/filter_bench.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

const std::string kMinifiedChecker = R"({
  "image": {"width": 64, "height": 48},
  "camera": {"position": [0, 0.5, 4], "target": [0, 0, -4], "fov_y": 60, "near": 0.05},
  "background": [0.55, 0.7, 0.9],
  "textures": {"checker": {"pattern": "checkerboard", "size": [256, 256], "cells": 8}},
  "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": [20, 1, 20]}, "uv_scale": [20, 20]}],
  "filters": ["hw-nearest", "hw-trilinear", "hw-aniso-16", "trilinear", "aniso-16", "line", "ewa"],
  "bench": {"max_rmse": {"default": 0.5}}})";

bool finiteNumber(const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

bool systemMatplotlib() { return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0; }

TEST(BenchCli, ReportHasEveryModeWithFiniteNumbers) {
  TempDir dir;
  auto scene = dir.write("checker.json", kMinifiedChecker);
  auto out = dir / "out";
  CommandResult r = runCli("bench " + scene.string() + " -o " + out.string() + " --runs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(out / "report.md"));
  nlohmann::json report = readJson(out / "report.json");
  ASSERT_EQ(report["scenes"].size(), 1u);
  const auto& s = report["scenes"][0];
  std::vector<std::string> expected = {"hw-nearest", "hw-trilinear", "hw-aniso-16",    "trilinear",    "aniso-16",
                                       "line",       "ewa",          "oiio-trilinear", "oiio-aniso-16"};
  ASSERT_EQ(s["modes"].size(), expected.size());
  std::ifstream md_in(out / "report.md");
  std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  double previous_time = 0;
  for (const auto& name : expected) {
    SCOPED_TRACE(name);
    auto it = std::find_if(s["modes"].begin(), s["modes"].end(), [&](const auto& m) { return m["mode"] == name; });
    ASSERT_NE(it, s["modes"].end());
    const auto& m = *it;
    EXPECT_TRUE(finiteNumber(m["rmse"]));
    EXPECT_TRUE(finiteNumber(m["max_abs"]));
    EXPECT_TRUE(finiteNumber(m["psnr"]));
    EXPECT_TRUE(finiteNumber(m["time_ms"]) && m["time_ms"].get<double>() > 0);
    EXPECT_TRUE(finiteNumber(m["wall_ms"]) && m["wall_ms"].get<double>() > 0);
    EXPECT_EQ(m["wall_ms_runs"].size(), 2u);
    EXPECT_EQ(m["non_finite"], 0);
    EXPECT_EQ(m["pass"], true);
    bool cpu = m["family"] == "cpu";
    EXPECT_EQ(m["gpu_ms_runs"].size(), cpu ? 0u : 2u);
    // The spread beside the median: the runs' fastest and slowest, as the runs listed.
    const auto& runs = cpu ? m["wall_ms_runs"] : m["gpu_ms_runs"];
    EXPECT_DOUBLE_EQ(m["time_ms_min"].get<double>(), std::min(runs[0].get<double>(), runs[1].get<double>()));
    EXPECT_DOUBLE_EQ(m["time_ms_max"].get<double>(), std::max(runs[0].get<double>(), runs[1].get<double>()));
    EXPECT_LE(m["time_ms_min"].get<double>(), m["time_ms"].get<double>());
    EXPECT_GE(m["time_ms_max"].get<double>(), m["time_ms"].get<double>());
    if (name != "hw-nearest") {
      // Everything else needs the mip chain: a third of level 0 in 2D.
      EXPECT_GT(m["extra_bytes"].get<uint64_t>(), 0u);
      EXPECT_NEAR(m["extra_ratio"].get<double>(), 1.0 / 3.0, 0.01);
    } else {
      EXPECT_EQ(m["extra_bytes"], 0);
    }
    EXPECT_NE(md.find("| " + name + " |"), std::string::npos);
  }
  for (const auto& m : s["modes"]) {  // sorted by time
    EXPECT_GE(m["time_ms"].get<double>(), previous_time);
    previous_time = m["time_ms"].get<double>();
  }
  EXPECT_TRUE(s["uncertain_orderings"].is_array());
  const auto& ref = s["reference"];
  EXPECT_EQ(ref["non_finite"], 0);
  EXPECT_TRUE(finiteNumber(ref["k_vs_4k_rmse"]));
  EXPECT_GE(ref["k_min"].get<int>(), 64);
  EXPECT_NE(md.find("K vs 4K RMSE"), std::string::npos);
  EXPECT_EQ(std::filesystem::exists(out / "error_vs_time.png"), systemMatplotlib()) << r.output;
}

TEST(BenchCli, WithoutMatplotlibTheReportsAreWrittenAndThePlotIsSkipped) {
  TempDir dir;
  auto scene = dir.write("checker.json", kMinifiedChecker);
  auto out = dir / "out";
  // An interpreter that is not there stands for one without matplotlib (the script exits 3 then).
  std::string command = "TEXFILTER_PLOT_PYTHON=/nonexistent/python3 " + std::string(TEXFILTER_CLI) + " bench " +
                        scene.string() + " -o " + out.string() +
                        " --runs 1 --no-peer --filter hw-trilinear --reference-samples 16 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
  int status = ::pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  EXPECT_NE(output.find("plot skipped"), std::string::npos) << output;
  EXPECT_TRUE(std::filesystem::exists(out / "report.md"));
  EXPECT_TRUE(std::filesystem::exists(out / "report.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "error_vs_time.png"));
}

TEST(BenchCli, PlotScriptWithoutMatplotlibExitsThree) {
  // The PATH python3 on some machines (pyenv) has no matplotlib; only then is there one to try.
  if (std::system("python3 -c 'import matplotlib' >/dev/null 2>&1") == 0 ||
      std::system("python3 -c 'pass' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no python3 without matplotlib on PATH";
  TempDir dir;
  auto json = dir.write("r.json", R"({"scenes": []})");
  std::string command = "python3 " + std::string(TEXFILTER_SOURCE_DIR) + "/tools/plot_error_vs_time.py " +
                        json.string() + " " + (dir / "p.png").string() + " >/dev/null 2>&1";
  int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

TEST(BenchCli, StressSuiteAtASmallSizeHasNoNanAndMeetsItsBounds) {
  TempDir dir;
  auto out = dir / "out";
  CommandResult r = runCli("bench " + std::string(TEXFILTER_SOURCE_DIR) +
                           "/scenes/stress/*.json --size 64x48 --runs 1 -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json report = readJson(out / "report.json");
  EXPECT_GE(report["scenes"].size(), 10u);
  for (const auto& s : report["scenes"]) {
    SCOPED_TRACE(s["scene"].get<std::string>());
    EXPECT_GT(s["reference"]["covered_pixels"].get<int>(), 0);
    EXPECT_EQ(s["reference"]["non_finite"], 0);
    EXPECT_TRUE(s["converged"].is_boolean());  // reported; asserted in reference_test (it is no scene bound)
    for (const auto& m : s["modes"]) {
      SCOPED_TRACE(m["mode"].get<std::string>());
      EXPECT_EQ(m["non_finite"], 0);
      ASSERT_TRUE(m["max_rmse"].is_number()) << "every stress scene states a bound for every mode";
      EXPECT_LE(m["rmse"].get<double>(), m["max_rmse"].get<double>());
      EXPECT_EQ(m["pass"], true);
    }
  }
}

// Scene and mode names longer than any fixed width: every row's columns start where the header's do.
TEST(BenchCli, ConsoleTableColumnsAreAsWideAsTheLongestNames) {
  TempDir dir;
  auto scene = dir.write("a-scene-with-a-rather-long-name.json", R"({
    "image": {"width": 32, "height": 24},
    "camera": {"position": [0, 0.5, 4], "target": [0, 0, -4]},
    "textures": {"checker": {"pattern": "checkerboard", "size": [64, 64], "cells": 8}},
    "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": [20, 1, 20]}, "uv_scale": [8, 8]}],
    "filters": ["hw-nearest-mip-nearest", "hw-trilinear"]})");
  CommandResult r = runCli("bench " + scene.string() + " -o " + (dir / "out").string() +
                           " --runs 1 --no-peer --reference-samples 16");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  std::string header;
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("scene ", 0) == 0) header = line;
    if (line.rfind("a-scene-with-a-rather-long-name ", 0) == 0 && line.find("reference:") == std::string::npos)
      rows.push_back(line);
  }
  ASSERT_FALSE(header.empty()) << r.output;
  ASSERT_EQ(rows.size(), 2u) << r.output;
  // Where each column starts in a line: after a run of spaces (the first at 0).
  auto starts = [](const std::string& line) {
    std::vector<size_t> at = {0};
    for (size_t i = 1; i < line.size(); ++i)
      if (line[i] != ' ' && line[i - 1] == ' ') at.push_back(i);
    return at;
  };
  const size_t mode = header.find(" mode ") + 1, kind = header.find(" kind ") + 1, result = header.find("result");
  for (const auto& row : rows) {
    SCOPED_TRACE(row);
    std::vector<size_t> at = starts(row);
    ASSERT_GE(at.size(), 3u);
    EXPECT_EQ(at[1], mode) << header;
    EXPECT_EQ(at[2], kind) << header;
    EXPECT_EQ(at.back(), result) << header;  // pass/FAIL under "result": every number column in between lines up
  }
  EXPECT_TRUE(rows[0].find(" hw-nearest-mip-nearest ") != std::string::npos ||
              rows[1].find(" hw-nearest-mip-nearest ") != std::string::npos);
}

// A reference whose pixels have all the strata the cap allows and still disagrees between K and
// 4K: the warning says the cap is what to raise (the other knobs would change nothing).
TEST(BenchCli, UnconvergedReferenceAtItsStrataCapNamesTheCap) {
  TempDir dir;
  CommandResult r = runCli("bench " + std::string(TEXFILTER_SOURCE_DIR) +
                           "/scenes/stress/extreme_minification.json --size 32x24 --runs 1 --no-peer --filter sat "
                           "--reference-max-axis 8 -o " +
                           (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << "sat is measured against a reference this coarse and misses its bound: " << r.output;
  EXPECT_NE(r.output.find("NOT converged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("its pixels reach bench.reference_max_axis = 8 strata per axis: raise it "
                          "(--reference-max-axis)"),
            std::string::npos)
      << r.output;
  nlohmann::json report = readJson(dir / "out" / "report.json");
  EXPECT_EQ(report["scenes"][0]["converged"], false);
}

class BenchTest : public VulkanTest {};

// OpenImageIO's trilinear filters the same chain with the same derivatives; it picks its level
// from its own filter-width rule rather than Vulkan's rho and lavapipe's per-quad LOD, so it is
// close to the hardware's score but not equal: within 20% + 0.005 (measured: 7% on the default scene).
TEST_F(BenchTest, OiioTrilinearScoresCloseToHardwareTrilinearOnAMinifiedChecker) {
  SceneDesc scene = parseSceneText(kMinifiedChecker, "checker.json");
  scene.filters = {*parseFilterMode("hw-trilinear")};
  BenchOptions options;
  options.runs = 1;
  SceneBench s = benchScene(device(), shaders(), scene, options);
  auto find = [&](const std::string& name) {
    return *std::find_if(s.modes.begin(), s.modes.end(), [&](const ModeResult& m) { return m.name == name; });
  };
  double hw = find("hw-trilinear").metrics.rmse, oiio = find("oiio-trilinear").metrics.rmse;
  EXPECT_GT(hw, 0.02);  // a minified checker: trilinear has real error to compare
  EXPECT_NEAR(oiio, hw, 0.2 * hw + 0.005) << "oiio " << oiio << ", hw " << hw;
  EXPECT_LT(find("oiio-aniso-16").metrics.rmse, oiio) << "anisotropic beats trilinear on a receding plane";
}

TEST(BenchSceneField, ParsesBoundsAndReferenceSettings) {
  auto parse = [](const std::string& bench) {
    std::string text = kMinifiedChecker;
    text.replace(text.find(R"("bench": {"max_rmse": {"default": 0.5}})"),
                 std::string(R"("bench": {"max_rmse": {"default": 0.5}})").size(), R"("bench": )" + bench);
    return parseSceneText(text, "s.json");
  };
  SceneDesc s = parse(R"({"max_rmse": {"default": 0.2, "nearest": 0.5, "oiio-aniso-16": 0.1}, "reference_samples": 100,
                          "reference_density": 2})");
  ASSERT_TRUE(s.bench.max_rmse.has_value());
  EXPECT_FLOAT_EQ(float(*s.bench.max_rmse), 0.2f);  // read as fp32 like every scene number
  EXPECT_FLOAT_EQ(float(s.bench.max_rmse_by_mode.at("nearest")), 0.5f);
  EXPECT_FLOAT_EQ(float(s.bench.max_rmse_by_mode.at("oiio-aniso-16")), 0.1f);
  EXPECT_EQ(s.bench.reference_samples, 100u);
  EXPECT_EQ(s.bench.reference_density, 2.0f);
  EXPECT_FLOAT_EQ(float(parse(R"({"max_rmse": 0.3})").bench.max_rmse.value_or(0)), 0.3f);
  EXPECT_FALSE(parse("{}").bench.max_rmse.has_value());
  EXPECT_EQ(parse("{}").bench.reference_samples, 256u);
  auto error = [&](const std::string& bench) {
    try {
      parse(bench);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(R"({"max_rmse": {"nearst": 0.5}})").find("bench.max_rmse.nearst: unknown filter mode"),
            std::string::npos);
  EXPECT_NE(error(R"({"max_rmse": -1})").find("bench.max_rmse"), std::string::npos);
  EXPECT_NE(error(R"({"reference_samples": 0})").find("bench.reference_samples"), std::string::npos);
  EXPECT_NE(error(R"({"samples": 4})").find("unknown key"), std::string::npos);
}

}  // namespace
}  // namespace tf::test
