// Finding the command a user meant: the first word of a command line that is not an option (nor an
// option's value), and the options of a command line that its command does not have (the nearest
// known name of each: core/nearest_name.h).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tf {

// The first argument after argv[0] that is neither an option nor the value of one of
// `options_with_values` (e.g. --device 1); nothing when there is none.
std::optional<std::string> firstCommandWord(int argc, const char* const* argv,
                                            const std::set<std::string>& options_with_values);

// The arguments after argv[0] that look like long options (--name or --name=value) and are not in
// `known` (spelled with their dashes), without their values.
std::vector<std::string> unknownLongOptions(int argc, const char* const* argv, const std::vector<std::string>& known);

}  // namespace tf
