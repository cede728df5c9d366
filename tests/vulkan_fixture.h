// Test fixture for everything that touches Vulkan: one device per test suite with the Khronos
// validation layer on, and a check after each test that the layer reported nothing.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string_view>

#include "render/device_fit.h"
#include "scene/filter_registry.h"
#include "vk/device.h"
#include "vk/shader_library.h"

namespace tf::test {

class VulkanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    DeviceOptions options;
    options.validation = true;
    // TEXFILTER_TEST_HIDE_FEATURES=pushDescriptors runs the suites on the descriptor-set path of
    // devices without push descriptors, on a device that has them.
    const char* hide = std::getenv("TEXFILTER_TEST_HIDE_FEATURES");
    options.hide_push_descriptors = hide && std::string_view(hide).find("pushDescriptors") != std::string_view::npos;
    device_ = std::make_unique<Device>(options);
    shaders_ = std::make_unique<ShaderLibrary>(defaultShaderDir());
  }
  static void TearDownTestSuite() {
    shaders_.reset();
    device_.reset();
  }
  void SetUp() override { messages_before_ = device_->validationMessageCount(); }
  void TearDown() override {
    EXPECT_EQ(device_->validationMessageCount(), messages_before_)
        << "the validation layer reported messages during this test (printed above)";
  }

  static Device& device() { return *device_; }
  static ShaderLibrary& shaders() { return *shaders_; }
  // Whether the device has the optional features `mode` needs (SwiftShader has no fp64 for the
  // summed-area tables): a test of every mode checks the others there.
  static bool runsHere(const FilterMode& mode) { return featureModeLacks(mode, device().capabilities()).empty(); }
  static bool runsHere(const std::string& mode_name) {
    std::optional<FilterMode> mode = parseFilterMode(mode_name);
    return !mode || runsHere(*mode);
  }

 private:
  static inline std::unique_ptr<Device> device_;
  static inline std::unique_ptr<ShaderLibrary> shaders_;
  uint64_t messages_before_ = 0;
};

}  // namespace tf::test
