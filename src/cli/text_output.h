// Where a command's generated text goes (schema, man-page, completion): standard output, or with
// -o FILE that file, written atomically (eval/image_writer.h), so a failed write keeps the old one.
#pragma once

#include <string>

namespace tf {

// Prints `text` when `output` is empty, else writes it to the file `output`; returns kExitOk.
int printOrWriteText(const std::string& output, const std::string& text);

}  // namespace tf
