// The known name nearest to a mistyped one, for "did you mean ...?" in the messages about
// commands, options, scene keys and filter mode names.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tf {

// The name of `names` closest to `word` by edit distance, or nothing when none is near enough to
// be a typo (more than a third of the letters, at least 2, wrong). A name that `word` begins
// (benchmark: bench) or that begins with `word` (ben: bench) counts as one edit; among equally
// near names the one closest in length wins, then the earlier.
std::optional<std::string> nearestName(const std::string& word, const std::vector<std::string>& names);

// "; did you mean 'NAME'?" for the nearest name, or "" when there is none.
std::string didYouMean(const std::string& word, const std::vector<std::string>& names);

}  // namespace tf
