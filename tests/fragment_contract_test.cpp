// shaders/include/fragment_common.glsl's contract: every filter mode's fragment shader defines
// main() and writes out_color only as shade() of its filtered value (the evaluation passes write
// their own values).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

TEST(FragmentContract, FilterModesWriteTheShadedValueFromMain) {
  const fs::path filters = fs::path(TEXFILTER_SOURCE_DIR) / "shaders/filters";
  const std::regex write(R"(out_color\s*=\s*([A-Za-z_]*)\s*\()");
  int shaders = 0;
  for (const auto& entry : fs::directory_iterator(filters)) {
    if (entry.path().extension() != ".frag") continue;
    ++shaders;
    const std::string text = readFile(entry.path());
    const std::string name = entry.path().filename().string();
    EXPECT_NE(text.find("void main()"), std::string::npos) << name;
    int writes = 0;
    for (std::sregex_iterator it(text.begin(), text.end(), write), end; it != end; ++it, ++writes)
      EXPECT_EQ((*it)[1].str(), "shade") << name << ": " << it->str();
    EXPECT_GT(writes, 0) << name;
    // Every write is one of the matches above.
    size_t count = 0;
    for (size_t at = text.find("out_color"); at != std::string::npos; at = text.find("out_color", at + 1)) ++count;
    EXPECT_EQ(count, size_t(writes)) << name;
  }
  EXPECT_GT(shaders, 10);
  const std::string v1 = readFile(fs::path(TEXFILTER_SOURCE_DIR) / "shaders/include/texfilter/filter_v1.glsl");
  EXPECT_NE(v1.find("void main() { out_color = shade(filterTexture(pixelFootprint())); }"), std::string::npos);
}

}  // namespace
}  // namespace tf::test
