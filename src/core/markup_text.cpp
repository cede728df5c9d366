// The encodings of markup_text.h.
#include "core/markup_text.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace tf {

std::string htmlText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  return out;
}

std::string urlPath(std::string_view path) {
  std::string out;
  for (unsigned char c : path) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
        c == '.' || c == '~' || c == '/') {
      out += char(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof(hex), "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

std::string markdownText(std::string_view text) {
  // Every ASCII punctuation character CommonMark lets a backslash escape, but those that start
  // nothing inside a line (. , : ; / = % ? @ ' " -) are left for readability.
  static const char* const kEscaped = "\\`*_{}[]()<>#+!|~&$^";
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    const uint8_t b = uint8_t(c);
    if (b < 0x20 || b == 0x7F)
      out += ' ';
    else if (std::strchr(kEscaped, c) != nullptr)
      out += std::string("\\") + c;
    else
      out += c;
  }
  return out;
}

}  // namespace tf
