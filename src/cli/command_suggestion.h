// Finding the command a user meant: the first word of a command line that is not an option (nor an
// option's value), and the known command nearest to a mistyped one, for "did you mean 'render'?".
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

// The known command closest to `word` (edit distance, ties to the earlier one; a command that
// `word` is a prefix of counts as close), or nothing when none is near enough to be a typo.
std::optional<std::string> nearestCommand(const std::string& word, const std::vector<std::string>& commands);

}  // namespace tf
