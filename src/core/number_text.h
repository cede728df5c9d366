// A number as report text: printf-formatted, with NaN and infinities spelled out (the benchmark's
// Markdown and HTML reports; JSON writes them as null instead).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace tf {

inline std::string formatNumber(const char* format, double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

}  // namespace tf
