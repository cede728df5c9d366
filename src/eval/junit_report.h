// JUnit XML, the test report format CI servers read (Jenkins, GitLab, GitHub actions that
// publish test results): one <testsuite> per group (a scene), one <testcase> per result (a mode
// or a mode pair), a <failure> or <error> with its message, counts on every suite. Written by
// `check --junit` and `compare --junit`; tests read it back with junitparser.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "eval/run_info.h"

namespace tf {

struct JunitCase {
  std::string suite;  // the <testsuite> it belongs to (cases of one suite stay in first-seen order)
  std::string name;
  enum class Outcome { Pass, Failure, Error } outcome = Outcome::Pass;
  std::string type;     // the failure's or error's kind ("fail", "no_golden", ...)
  std::string message;  // one line
  std::string details;  // the element's text: numbers, the worst pixel, the pictures' paths
  std::string output;   // <system-out>: a passing case's warning, for example
  double seconds = 0;
};

// The whole document; `name` names the <testsuites> ("texfilter check").
std::string junitXml(const std::string& name, const std::vector<JunitCase>& cases, const RunInfo& run);
void writeJunit(const std::filesystem::path& file, const std::string& name, const std::vector<JunitCase>& cases,
                const RunInfo& run);

}  // namespace tf
