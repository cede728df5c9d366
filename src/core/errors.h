// Error types and the process exit codes they map to (documented in docs/commands.md):
// 0 success, 1 a comparison outside its tolerance, 2 bad input or usage, 3 Vulkan/device failure.
#pragma once

#include <stdexcept>
#include <string>

#include "core/printable_text.h"

namespace tf {

enum ExitCode : int {
  kExitOk = 0,
  kExitToleranceFailed = 1,
  kExitBadInput = 2,
  kExitDeviceFailure = 3,
};

// Bad user input: a scene file, an image, a command-line value. The message names the file and
// the field (a JSON path such as `objects[2].transform.scale`) and what was expected. Invalid
// UTF-8 and control characters in it are escaped and each line is bounded (printable_text.h).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(printableText(message)) {}
};

// A Vulkan call failed, or no suitable device exists.
class DeviceError : public std::runtime_error {
 public:
  explicit DeviceError(const std::string& message) : std::runtime_error(printableText(message)) {}
};

}  // namespace tf
