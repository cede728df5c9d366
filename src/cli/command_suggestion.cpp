// Command words and typo suggestions (see command_suggestion.h).
#include "cli/command_suggestion.h"

#include <algorithm>

namespace tf {

namespace {

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::optional<std::string> firstCommandWord(int argc, const char* const* argv,
                                            const std::set<std::string>& options_with_values) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("-", 0) == 0) {
      if (options_with_values.count(arg)) ++i;  // its value is the next argument
      continue;
    }
    return arg;
  }
  return std::nullopt;
}

std::optional<std::string> nearestCommand(const std::string& word, const std::vector<std::string>& commands) {
  std::optional<std::string> best;
  size_t best_distance = 0;
  for (const auto& command : commands) {
    size_t d = command.rfind(word, 0) == 0 && !word.empty() ? 1 : editDistance(word, command);
    if (!best || d < best_distance) {
      best = command;
      best_distance = d;
    }
  }
  // A third of the letters wrong (at least 2) is still a typo; more is another word.
  if (!best || best_distance > std::max<size_t>(2, word.size() / 3)) return std::nullopt;
  return best;
}

}  // namespace tf
