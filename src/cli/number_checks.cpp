// Finite-number checks for command-line options (see number_checks.h).
#include "cli/number_checks.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

namespace tf {

namespace {

std::optional<double> finiteNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string formatted(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

CLI::Validator finitePositive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        auto value = finiteNumber(text);
        if (!value || *value <= 0) return "expected a positive finite number, got '" + text + "'";
        return "";
      },
      "POSITIVE");
}

CLI::Validator finiteRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        auto value = finiteNumber(text);
        if (!value || *value < lo || *value > hi)
          return "expected a finite number from " + formatted(lo) + " to " + formatted(hi) + ", got '" + text + "'";
        return "";
      },
      "FLOAT in [" + formatted(lo) + " - " + formatted(hi) + "]");
}

}  // namespace tf
