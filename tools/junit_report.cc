#include "tools/junit_report.h"

#include <cstdio>

namespace wmr {
namespace {

std::string escape_xml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default: {
        const auto byte = static_cast<unsigned char>(c);
        // XML 1.0 forbids most control characters even as character references.
        out += (byte < 0x20 && c != '\t' && c != '\n' && c != '\r') ? '?' : c;
      }
    }
  }
  return out;
}

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

}  // namespace

std::string junit_xml(const JunitReport& report) {
  int failures = 0;
  int errors = 0;
  double total_time = 0.0;
  for (const JunitTestCase& c : report.test_cases) {
    failures += c.outcome == JunitTestCase::Outcome::kFailure ? 1 : 0;
    errors += c.outcome == JunitTestCase::Outcome::kError ? 1 : 0;
    total_time += c.time;
  }
  const std::string counts = " tests=\"" + std::to_string(report.test_cases.size()) +
                             "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
                             std::to_string(errors) + "\"";
  const std::string name = escape_xml(report.name);
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites name=\"" + name + "\"" + counts + " time=\"" + seconds(total_time) + "\">\n";
  xml += "  <testsuite name=\"" + name + "\"" + counts + " skipped=\"0\" time=\"" +
         seconds(total_time) + "\">\n";
  for (const JunitTestCase& c : report.test_cases) {
    xml += "    <testcase name=\"" + escape_xml(c.name) + "\" classname=\"" +
           escape_xml(c.classname) + "\" file=\"" + escape_xml(c.file) + "\" time=\"" +
           seconds(c.time) + "\"";
    if (c.outcome == JunitTestCase::Outcome::kPassed) {
      xml += "/>\n";
      continue;
    }
    const char* element = c.outcome == JunitTestCase::Outcome::kFailure ? "failure" : "error";
    xml += ">\n      <" + std::string(element) + " message=\"" + escape_xml(c.message) +
           "\" type=\"" + escape_xml(c.type) + "\">" + escape_xml(c.details) + "</" + element +
           ">\n    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace wmr
