#pragma once

#include <string>
#include <utility>
#include <vector>

namespace wmr {

/// One JUnit <testcase>: a scenario that `wmrsim check` ran (or could not run).
struct JunitTestCase {
  enum class Outcome { kPassed, kFailure, kError };
  std::string name;       // the scenario's name (its file stem when it did not load)
  std::string classname;  // groups test cases in CI views, e.g. "wmrsim.kinematic"
  std::string file;       // the scenario file, as given
  double time{0.0};       // wall time of the run [s], >= 0
  Outcome outcome{Outcome::kPassed};
  std::string type;     // failure/error type, e.g. "threshold_missed", "bad_input"
  std::string message;  // one line: what failed (metric, value, limit) or the error
  std::string details;  // the element's text: every check, one per line
  // <properties><property name value/>...</properties>, e.g. each metric against the
  // baseline; none: no element.
  std::vector<std::pair<std::string, std::string>> properties;
  std::string system_out;  // <system-out> text, e.g. the baseline table; empty: none
};

/// A whole `wmrsim check`: one <testsuite> inside <testsuites>.
struct JunitReport {
  std::string name{"wmrsim check"};
  std::vector<JunitTestCase> test_cases;
};

/// The report as JUnit XML (the schema Jenkins, GitLab and GitHub reporters read):
/// <testsuites tests failures errors time><testsuite ...><testcase name classname
/// file time>[<properties><property name value/>...</properties>][<failure|error message
/// type>details</...>][<system-out>text</system-out>]</testcase>...; counts and
/// times are totals over the test cases. Text and attributes are escaped; characters
/// XML 1.0 cannot carry (control characters other than tab, newline, return) are
/// replaced by '?'.
std::string junit_xml(const JunitReport& report);

}  // namespace wmr
