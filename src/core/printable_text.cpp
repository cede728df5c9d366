// Escaping and bounding of error text (see printable_text.h).
#include "core/printable_text.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace tf {

namespace {

// The length of the valid UTF-8 sequence at the start of `s` (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0.
size_t utf8SequenceLength(std::string_view s) {
  const auto b = [&](size_t i) { return uint8_t(s[i]); };
  const auto continuation = [&](size_t i) { return i < s.size() && (b(i) & 0xC0) == 0x80; };
  const uint8_t lead = b(0);
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return continuation(1) ? 2 : 0;
  if (lead >= 0xE0 && lead <= 0xEF) {
    if (!continuation(1) || !continuation(2)) return 0;
    if (lead == 0xE0 && b(1) < 0xA0) return 0;   // overlong
    if (lead == 0xED && b(1) >= 0xA0) return 0;  // surrogate
    return 3;
  }
  if (lead >= 0xF0 && lead <= 0xF4) {
    if (!continuation(1) || !continuation(2) || !continuation(3)) return 0;
    if (lead == 0xF0 && b(1) < 0x90) return 0;   // overlong
    if (lead == 0xF4 && b(1) >= 0x90) return 0;  // above U+10FFFF
    return 4;
  }
  return 0;
}

}  // namespace

std::string printableText(std::string_view text, size_t max_line_bytes) {
  std::string out;
  out.reserve(std::min(text.size(), max_line_bytes + 64));
  size_t line_bytes = 0;
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '\n') {
      out += '\n';
      line_bytes = 0;
      ++i;
      continue;
    }
    if (line_bytes >= max_line_bytes) {
      size_t end = text.find('\n', i);
      size_t rest = (end == std::string_view::npos ? text.size() : end) - i;
      out += "... (" + std::to_string(rest) + " more bytes)";
      i += rest;
      continue;
    }
    size_t n = utf8SequenceLength(text.substr(i));
    const uint8_t c = uint8_t(text[i]);
    if (n == 0 || (n == 1 && (c < 0x20 || c == 0x7F) && c != '\t')) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02X", c);
      out += escaped;
      line_bytes += 4;
      ++i;
    } else {
      out.append(text.substr(i, n));
      line_bytes += n;
      i += n;
    }
  }
  return out;
}

}  // namespace tf
