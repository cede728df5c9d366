// Command-line checks for floating-point options that refuse NaN and infinities too: CLI11's
// PositiveNumber and Range compare with < and >, which "nan" passes (`--timeout nan` was
// accepted and never timed out).
#pragma once

#include <CLI/CLI.hpp>

namespace tf {

// A finite number > 0.
CLI::Validator finitePositive();
// A finite number in [lo, hi].
CLI::Validator finiteRange(double lo, double hi);

}  // namespace tf
