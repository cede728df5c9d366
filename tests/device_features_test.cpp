// What a device lacks, in the words the warnings and errors use (render/device_fit.h,
// vk/device.h): the features named, none when present, and only the modes that need them.
#include <gtest/gtest.h>

#include "render/device_fit.h"
#include "scene/filter_registry.h"
#include "vk/device.h"

namespace tf::test {
namespace {

DeviceCapabilities everything() {
  DeviceCapabilities c;
  c.push_descriptors = c.float64 = c.int64 = c.float16 = c.buffer_device_address = c.sampler_anisotropy = true;
  return c;
}

FilterMode mode(const std::string& name) {
  auto parsed = parseFilterMode(name, {});
  EXPECT_TRUE(parsed) << name;
  return *parsed;
}

TEST(DeviceFeaturesTest, Fp64TablesLackNamesEachMissingFeatureInOrder) {
  DeviceCapabilities c = everything();
  EXPECT_TRUE(c.fp64Tables());
  EXPECT_EQ(c.fp64TablesLack(), "");
  c.float64 = c.int64 = false;  // SwiftShader
  EXPECT_FALSE(c.fp64Tables());
  EXPECT_EQ(c.fp64TablesLack(), "shaderFloat64, shaderInt64");
  c = everything();
  c.buffer_device_address = false;
  EXPECT_EQ(c.fp64TablesLack(), "bufferDeviceAddress");
}

TEST(DeviceFeaturesTest, OnlyTheModesThatNeedAFeatureLackIt) {
  DeviceCapabilities c = everything();
  for (const char* name : {"sat", "hw-aniso-16", "trilinear", "ewa"}) EXPECT_EQ(featureModeLacks(mode(name), c), "");
  c.float64 = c.int64 = false;
  EXPECT_EQ(featureModeLacks(mode("sat"), c), "shaderFloat64, shaderInt64 (for its summed-area table)");
  EXPECT_EQ(featureModeLacks(mode("hw-aniso-16"), c), "");
  EXPECT_EQ(featureModeLacks(mode("ewa"), c), "");
  c = everything();
  c.sampler_anisotropy = false;
  EXPECT_EQ(featureModeLacks(mode("hw-aniso-16"), c), "samplerAnisotropy");
  EXPECT_EQ(featureModeLacks(mode("aniso-16"), c), "");  // our own shader needs no sampler feature
  EXPECT_EQ(featureModeLacks(mode("sat"), c), "");
}

}  // namespace
}  // namespace tf::test
