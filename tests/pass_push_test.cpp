// PassPush (render/scene_renderer.h): a pass's push block travels byte for byte, with the object
// index written over its first member for each object.
#include <gtest/gtest.h>

#include <cstring>

#include "reference_types.h"
#include "render/scene_renderer.h"

namespace tf::test {
namespace {

TEST(PassPushTest, SetsTheObjectIndexAndKeepsTheRest) {
  gpu::ReferencePush block{};
  block.object_index = 99;
  block.pass_index = 3;
  block.band = 7;
  block.bands = 11;
  block.min_axis = 16;
  block.max_axis = 4095;
  block.density = 0.3f;
  const PassPush bytes = PassPush(block).forObject(5);
  ASSERT_EQ(bytes.size(), sizeof(gpu::ReferencePush));
  gpu::ReferencePush drawn;
  std::memcpy(&drawn, bytes.data(), sizeof(drawn));
  EXPECT_EQ(drawn.object_index, 5u);
  EXPECT_EQ(drawn.pass_index, 3u);
  EXPECT_EQ(drawn.band, 7u);
  EXPECT_EQ(drawn.bands, 11u);
  EXPECT_EQ(drawn.min_axis, 16u);
  EXPECT_EQ(drawn.max_axis, 4095u);
  EXPECT_EQ(drawn.density, 0.3f);
}

TEST(PassPushTest, DefaultIsTheFilterModesDrawPush) {
  const PassPush bytes = PassPush{}.forObject(2);
  ASSERT_EQ(bytes.size(), sizeof(gpu::DrawPush));
  gpu::DrawPush drawn;
  std::memcpy(&drawn, bytes.data(), sizeof(drawn));
  EXPECT_EQ(drawn.object_index, 2u);
  EXPECT_EQ(drawn.param0, 0u);
}

}  // namespace
}  // namespace tf::test
