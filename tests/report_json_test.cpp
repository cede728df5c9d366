// The conventions the JSON reports share (run_info.h): numbers that are not finite are null, never
// strings such as "inf"; the run facts; the command line quoted as a shell needs it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "eval/bench_report.h"
#include "eval/run_info.h"

namespace tf::test {
namespace {

// Every string value anywhere in `json` that spells a non-finite number.
std::vector<std::string> nonFiniteStrings(const nlohmann::json& json) {
  std::vector<std::string> found;
  if (json.is_string()) {
    std::string s = json.get<std::string>();
    if (s == "inf" || s == "-inf" || s == "nan" || s == "NaN") found.push_back(s);
  } else if (json.is_structured()) {
    for (const auto& item : json) {
      auto more = nonFiniteStrings(item);
      found.insert(found.end(), more.begin(), more.end());
    }
  }
  return found;
}

TEST(ReportJson, BenchWritesNonFiniteNumbersAsNull) {
  SceneBench scene;
  scene.scene = "s";
  ModeResult identical;
  identical.name = "hw-nearest";
  identical.family = ModeFamily::Hardware;
  identical.metrics.psnr = std::numeric_limits<double>::infinity();  // rmse 0
  identical.gpu_ms = 1.0;
  ModeResult broken = identical;
  broken.name = "ewa";
  broken.metrics.rmse = std::nan("");
  scene.modes = {identical, broken};
  scene.reference.k_vs_4k.psnr = std::numeric_limits<double>::infinity();
  nlohmann::json json = benchJson({scene}, BenchRunInfo{});
  EXPECT_TRUE(nonFiniteStrings(json).empty()) << json.dump();
  const auto& modes = json.at("scenes").at(0).at("modes");
  EXPECT_TRUE(modes.at(0).at("psnr").is_null());
  EXPECT_TRUE(modes.at(1).at("rmse").is_null());
  EXPECT_TRUE(json.at("scenes").at(0).at("reference").at("k_vs_4k_psnr").is_null());
  EXPECT_DOUBLE_EQ(modes.at(0).at("time_ms").get<double>(), 1.0);
}

TEST(ReportJson, RunInfoHasEveryFactAndNullForTheUnknown) {
  recordCommandLine(3, std::vector<const char*>{"texfilter", "check", "my scene.json"}.data());
  RunInfo info = collectRunInfo(nullptr);
  auto json = runInfoJson(info);
  EXPECT_EQ(json.at("command"), "texfilter check 'my scene.json'");
  EXPECT_EQ(json.at("version"), TEXFILTER_VERSION);
  EXPECT_FALSE(json.at("git_commit").get<std::string>().empty()) << "a commit, or \"unknown\" outside git";
  EXPECT_TRUE(json.at("device").is_null()) << "no device was used";
  EXPECT_TRUE(json.at("driver").is_null());
  EXPECT_EQ(json.at("date").get<std::string>().size(), std::string("2026-12-15T14:30:05Z").size());
  EXPECT_EQ(shellQuoted("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuoted("--size=64x48"), "--size=64x48");
  EXPECT_EQ(shellQuoted(""), "''");
  EXPECT_EQ(shellQuoted("a*"), "'a*'");
  recordCommandLine(0, nullptr);
}

}  // namespace
}  // namespace tf::test
