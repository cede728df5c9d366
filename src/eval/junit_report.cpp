// JUnit XML writing.
#include "eval/junit_report.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "eval/image_writer.h"

namespace tf {

namespace {

// Text and attribute values with the five XML entities escaped, and the characters XML 1.0 cannot
// hold at all (controls other than tab and newline) as '?'.
std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += (c < 0x20 && c != '\t' && c != '\n') ? '?' : char(c);
    }
  }
  return out;
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", s);
  return text;
}

struct SuiteCounts {
  size_t tests = 0, failures = 0, errors = 0;
  double seconds = 0;
};

}  // namespace

std::string junitXml(const std::string& name, const std::vector<JunitCase>& cases, const RunInfo& run) {
  std::vector<std::string> order;
  std::map<std::string, SuiteCounts> counts;
  SuiteCounts total;
  for (const auto& c : cases) {
    if (!counts.count(c.suite)) order.push_back(c.suite);
    SuiteCounts& s = counts[c.suite];
    for (SuiteCounts* t : {&s, &total}) {
      ++t->tests;
      t->failures += c.outcome == JunitCase::Outcome::Failure;
      t->errors += c.outcome == JunitCase::Outcome::Error;
      t->seconds += c.seconds;
    }
  }
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"" << xmlEscaped(name) << "\" tests=\"" << total.tests << "\" failures=\"" << total.failures
      << "\" errors=\"" << total.errors << "\" time=\"" << seconds(total.seconds) << "\">\n";
  for (const auto& suite : order) {
    const SuiteCounts& s = counts[suite];
    xml << "  <testsuite name=\"" << xmlEscaped(suite) << "\" tests=\"" << s.tests << "\" failures=\"" << s.failures
        << "\" errors=\"" << s.errors << "\" skipped=\"0\" time=\"" << seconds(s.seconds) << "\" timestamp=\""
        << xmlEscaped(run.date) << "\">\n"
        << "    <properties>\n"
        << "      <property name=\"device\" value=\"" << xmlEscaped(run.device) << "\"/>\n"
        << "      <property name=\"driver\" value=\"" << xmlEscaped(run.driver) << "\"/>\n"
        << "      <property name=\"software\" value=\"" << xmlEscaped(softwareName()) << "\"/>\n"
        << "      <property name=\"command\" value=\"" << xmlEscaped(run.command_line) << "\"/>\n"
        << "    </properties>\n";
    for (const auto& c : cases) {
      if (c.suite != suite) continue;
      xml << "    <testcase name=\"" << xmlEscaped(c.name) << "\" classname=\"" << xmlEscaped(suite) << "\" time=\""
          << seconds(c.seconds) << "\"";
      if (c.outcome == JunitCase::Outcome::Pass && c.output.empty()) {
        xml << "/>\n";
        continue;
      }
      xml << ">\n";
      if (c.outcome != JunitCase::Outcome::Pass) {
        const char* element = c.outcome == JunitCase::Outcome::Failure ? "failure" : "error";
        xml << "      <" << element << " type=\"" << xmlEscaped(c.type) << "\" message=\"" << xmlEscaped(c.message)
            << "\">" << xmlEscaped(c.details) << "</" << element << ">\n";
      }
      if (!c.output.empty()) xml << "      <system-out>" << xmlEscaped(c.output) << "</system-out>\n";
      xml << "    </testcase>\n";
    }
    xml << "  </testsuite>\n";
  }
  xml << "</testsuites>\n";
  return xml.str();
}

void writeJunit(const std::filesystem::path& file, const std::string& name, const std::vector<JunitCase>& cases,
                const RunInfo& run) {
  writeTextAtomically(file, junitXml(name, cases, run));
}

}  // namespace tf
