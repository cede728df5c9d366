// Command words and typo suggestions (see command_suggestion.h).
#include "cli/command_suggestion.h"

#include <algorithm>

namespace tf {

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

std::vector<std::string> unknownLongOptions(int argc, const char* const* argv, const std::vector<std::string>& known) {
  std::vector<std::string> unknown;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--") break;  // the rest are positionals
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) continue;
    arg = arg.substr(0, arg.find('='));
    if (std::find(known.begin(), known.end(), arg) == known.end()) unknown.push_back(arg);
  }
  return unknown;
}

}  // namespace tf
