// Typo suggestions (see nearest_name.h).
#include "core/nearest_name.h"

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

size_t lengthGap(const std::string& a, const std::string& b) {
  return a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
}

}  // namespace

std::optional<std::string> nearestName(const std::string& word, const std::vector<std::string>& names) {
  if (word.empty()) return std::nullopt;
  std::optional<std::string> best;
  size_t best_distance = 0;
  for (const auto& name : names) {
    if (name.empty() || name == word) continue;
    const bool prefix = name.rfind(word, 0) == 0 || word.rfind(name, 0) == 0;
    const size_t d = prefix ? 1 : editDistance(word, name);
    if (!best || d < best_distance || (d == best_distance && lengthGap(name, word) < lengthGap(*best, word))) {
      best = name;
      best_distance = d;
    }
  }
  if (!best || best_distance > std::max<size_t>(2, word.size() / 3)) return std::nullopt;
  return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& names) {
  auto nearest = nearestName(word, names);
  return nearest ? "; did you mean '" + *nearest + "'?" : std::string();
}

}  // namespace tf
