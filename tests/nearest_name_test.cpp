// "Did you mean": the nearest known name to a mistyped one (core/nearest_name.h).
#include <gtest/gtest.h>

#include "core/nearest_name.h"

namespace tf::test {
namespace {

const std::vector<std::string> kCommands = {"render", "compare",     "check", "watch", "view",
                                            "mips",   "bench-build", "bench", "sat",   "sat-accuracy",
                                            "schema", "devices",     "help"};

TEST(NearestName, TyposPrefixesAndLongerWordsFindTheirName) {
  EXPECT_EQ(nearestName("rendr", kCommands), "render");
  EXPECT_EQ(nearestName("chekc", kCommands), "check");
  EXPECT_EQ(nearestName("benchmark", kCommands), "bench");             // a longer word that begins with the name
  EXPECT_EQ(nearestName("ben", kCommands), "bench");                   // a prefix: the shorter of two names it begins
  EXPECT_EQ(nearestName("sat-accuracyy", kCommands), "sat-accuracy");  // not sat, which it also begins with
  EXPECT_EQ(nearestName("bench-builds", kCommands), "bench-build");
  EXPECT_EQ(nearestName("--sise", {"--size", "--filter", "--interp"}), "--size");
}

TEST(NearestName, FarWordsAndExactNamesGetNothing) {
  EXPECT_FALSE(nearestName("xyzzy", kCommands));
  EXPECT_FALSE(nearestName("", kCommands));
  EXPECT_FALSE(nearestName("render", {"render"}));  // nothing to correct
  EXPECT_FALSE(nearestName("abc", {}));
  EXPECT_EQ(didYouMean("rendr", kCommands), "; did you mean 'render'?");
  EXPECT_EQ(didYouMean("xyzzy", kCommands), "");
}

}  // namespace
}  // namespace tf::test
