// Error types and the process exit codes they map to (documented in README.md):
// 0 success, 1 a comparison outside its tolerance, 2 bad input or usage, 3 Vulkan/device failure.
#pragma once

#include <stdexcept>
#include <string>

namespace tf {

enum ExitCode : int {
  kExitOk = 0,
  kExitToleranceFailed = 1,
  kExitBadInput = 2,
  kExitDeviceFailure = 3,
};

// Bad user input: a scene file, an image, a command-line value. The message names the file and
// the field (a JSON path such as `objects[2].transform.scale`) and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Vulkan call failed, or no suitable device exists.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tf
