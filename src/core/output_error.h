// Writing an output file failed after the input was accepted (no space, a quota, an I/O error):
// exit code 4 (docs/commands.md), next to errors.h's 0-3. The message names the file; the previous file,
// if any, is untouched and no temporary is left (eval/output_file.h).
#pragma once

#include <stdexcept>

namespace tf {

constexpr int kExitWriteFailed = 4;

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tf
