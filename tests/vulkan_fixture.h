// Test fixture for everything that touches Vulkan: one device per test suite with the Khronos
// validation layer on, and a check after each test that the layer reported nothing.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "vk/device.h"
#include "vk/shader_library.h"

namespace tf::test {

class VulkanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    DeviceOptions options;
    options.validation = true;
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

 private:
  static inline std::unique_ptr<Device> device_;
  static inline std::unique_ptr<ShaderLibrary> shaders_;
  uint64_t messages_before_ = 0;
};

}  // namespace tf::test
