// Reads a JUnit XML file back with junitparser (Debian's python3-junitparser), a JUnit consumer
// nobody here wrote: suites, cases, outcomes, types, messages and texts, as JSON for a test to
// check; {"error": ...} when it cannot read the file.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "test_util.h"

namespace tf::test {

inline nlohmann::json readJunit(const std::filesystem::path& file) {
  const std::string script =
      "import json, sys, junitparser\n"
      "x = junitparser.JUnitXml.fromfile(sys.argv[1])\n"
      "print(json.dumps({'tests': x.tests, 'failures': x.failures, 'errors': x.errors, 'suites': [\n"
      "  {'name': s.name, 'tests': s.tests, 'failures': s.failures, 'errors': s.errors, 'cases': [\n"
      "    {'name': c.name, 'classname': c.classname, 'time': c.time, 'out': c.system_out,\n"
      "     'results': [{'kind': type(r).__name__, 'type': r.type, 'message': r.message, 'text': r.text}\n"
      "                 for r in c.result]} for c in s]} for s in x]}))\n";
  const TempDir dir;
  const std::filesystem::path program = dir.write("read_junit.py", script);
  CommandResult r = runShell("/usr/bin/python3 '" + program.string() + "' '" + file.string() + "'");
  if (r.exit_code != 0) return nlohmann::json{{"error", r.output}};
  try {
    return nlohmann::json::parse(r.output);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json{{"error", r.output}};
  }
}

}  // namespace tf::test
