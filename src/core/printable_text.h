// Error text made safe to print: bytes that are not valid UTF-8 and control characters (other
// than newlines) become \xNN escapes, and each line is cut to a bounded length, so a file name
// or a decoder's message can neither garble a terminal nor fill it (a crafted PSD once gave a
// 738 KB line).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace tf {

// Lines longer than this many bytes are cut and end in "... (N more bytes)".
constexpr size_t kMaxMessageLineBytes = 2000;

std::string printableText(std::string_view text, size_t max_line_bytes = kMaxMessageLineBytes);

}  // namespace tf
