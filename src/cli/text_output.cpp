// Standard output or an atomically written file (text_output.h).
#include "cli/text_output.h"

#include <iostream>

#include "core/errors.h"
#include "eval/image_writer.h"

namespace tf {

int printOrWriteText(const std::string& output, const std::string& text) {
  if (output.empty())
    std::cout << text;
  else
    writeTextAtomically(output, text);
  return int(kExitOk);
}

}  // namespace tf
