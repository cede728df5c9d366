// The number of device memory allocations a scene makes does not grow with its objects: a device
// may allow as few as 4096 at once (maxMemoryAllocationCount), and a scene may have 4096
// objects. The renderer packs every object's mesh and data into shared buffers; this counts the
// vkAllocateMemory calls (vk/resources.h) of a scene of 1 object and of 2000.
#include <gtest/gtest.h>

#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "vk/allocation_count.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

class DeviceMemoryCountTest : public VulkanTest {
 protected:
  // Allocations made while building a scene of `objects` objects (each shape in turn, on two
  // textures) and rendering it in every mode it lists.
  uint64_t allocationsFor(int objects) {
    std::string list;
    const char* shapes[] = {"cube", "sphere", "quad", "cylinder", "plane"};
    for (int i = 0; i < objects; ++i) {
      if (i) list += ",\n";
      const std::string shape = shapes[i % 5];
      const std::string detail = shape == "sphere"     ? R"("segments": 8, "rings": 4, )"
                                 : shape == "cylinder" ? R"("segments": 8, )"
                                                       : "";
      list += R"({"shape": ")" + shape + R"(", "texture": ")" + (i % 2 ? "b" : "a") + R"(", )" + detail +
              R"("transform": {"translate": [)" + std::to_string((i % 50) * 0.1 - 2.5) + ", " +
              std::to_string((i / 50) * 0.1 - 2.0) + R"(, -3], "scale": [0.04, 0.04, 0.04]}})";
    }
    const SceneDesc scene = loadSceneFile(dir_.write("scene" + std::to_string(objects) + ".json", R"({
      "image": {"width": 64, "height": 48},
      "camera": {"position": [0, 0, 1], "target": [0, 0, -3], "fov_y": 60},
      "textures": {"a": {"pattern": "checkerboard", "size": [64, 64], "cells": 8},
                   "b": {"pattern": "checkerboard", "size": [32, 32], "cells": 4}},
      "objects": [)" + list + R"(],
      "filters": ["hw-bilinear", "hw-trilinear", "trilinear", "sat"]})"));
    std::vector<FilterMode> modes;
    for (const char* name : {"hw-bilinear", "hw-trilinear", "trilinear", "sat"})
      if (runsHere(name)) modes.push_back(*parseFilterMode(name));
    const uint64_t before = deviceMemoryAllocationCount();
    {
      SceneRenderer renderer(device(), shaders(), scene, modes);
      for (const FilterMode& mode : modes) {
        const RenderedImage image = renderer.render(mode);
        EXPECT_EQ(image.width, 64u);
      }
    }
    return deviceMemoryAllocationCount() - before;
  }
  TempDir dir_;
};

TEST_F(DeviceMemoryCountTest, AllocationsDoNotGrowWithTheObjectCount) {
  const uint64_t one = allocationsFor(1);
  const uint64_t two = allocationsFor(2);  // both textures used
  const uint64_t many = allocationsFor(2000);
  EXPECT_GT(one, 0u) << "the counter counts nothing";
  EXPECT_EQ(two, many) << "2 objects: " << two << " allocations, 2000 objects: " << many;
  EXPECT_LE(one, two);
  EXPECT_LT(many, 100u) << "against a maxMemoryAllocationCount that may be 4096";
}

}  // namespace
}  // namespace tf::test
