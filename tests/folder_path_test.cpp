// core/folder_path.h: the one "inside this folder" test the include rule, the build's SPIR-V,
// check --update and hot reload share.
#include <gtest/gtest.h>

#include "core/folder_path.h"

namespace tf {
namespace {

TEST(FolderPath, AFolderHoldsItselfAndWhatLiesBelowIt) {
  EXPECT_TRUE(isInsideFolder("/r", "/r"));
  EXPECT_TRUE(isInsideFolder("/r/a.glsl", "/r"));
  EXPECT_TRUE(isInsideFolder("/r/x/y/z.glsl", "/r/"));
  EXPECT_TRUE(isInsideFolder("a/b.frag", "."));
}

TEST(FolderPath, NeighboursAndParentsAreOutside) {
  EXPECT_FALSE(isInsideFolder("/", "/r"));
  EXPECT_FALSE(isInsideFolder("/rr/a.glsl", "/r"));  // a prefix of the name is not the folder
  EXPECT_FALSE(isInsideFolder("/s/a.glsl", "/r"));
  EXPECT_FALSE(isInsideFolder("../a.glsl", "."));
}

TEST(FolderPath, DotDotIsResolvedBeforeTheTest) {
  EXPECT_FALSE(isInsideFolder("/r/x/../../s/a.glsl", "/r"));
  EXPECT_FALSE(isInsideFolder("a/../../b.frag", "."));
  EXPECT_TRUE(isInsideFolder("/r/x/../a.glsl", "/r"));
  EXPECT_TRUE(isInsideFolder("/r/./x/a.glsl", "/r/x/.."));
}

}  // namespace
}  // namespace tf
