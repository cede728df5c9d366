// What every command that draws runs on: the Vulkan device chosen by the global options, the
// shader library (--shader-dir or the default folder), and the validation check each such command
// ends with (any validation message makes the run fail, exit 3).
#pragma once

#include <filesystem>

#include "cli/global_options.h"
#include "vk/device.h"
#include "vk/shader_library.h"

namespace tf {

// --shader-dir, or defaultShaderDir() when it is not given.
std::filesystem::path shaderDirOf(const GlobalOptions& global);

// Made where a command needs the device (after its arguments are checked): the device first, then
// the shader library. Throws DeviceError when no device can be made.
class CommandContext {
 public:
  explicit CommandContext(const GlobalOptions& global);

  Device& device() { return device_; }
  ShaderLibrary& shaders() { return shaders_; }
  const GlobalOptions& global() const { return global_; }

  // Throws DeviceError when validation was on and reported anything; called where the command's
  // work is done.
  void checkValidationClean() const;

 private:
  const GlobalOptions& global_;
  Device device_;
  ShaderLibrary shaders_;
};

}  // namespace tf
