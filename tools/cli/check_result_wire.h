#pragma once

#include <string>

#include "tools/cli/junit_report.h"
#include "tools/report/check_report.h"

namespace wmr {

/// What checking one scenario gives: its JUnit test case, its report entry (before any
/// baseline comparison, which the parent makes) and its exit code.
struct CheckedScenarioResult {
  int exit_code{0};
  JunitTestCase test_case;
  ScenarioReport report;
};

/// The result as bytes, for the process that ran the scenario to hand to the check:
/// numbers bit for bit (NaN and infinities included), so that reports built from it are
/// the same as from the original.
std::string encode_check_result(const CheckedScenarioResult& result);

/// The result back; throws std::runtime_error on bytes that encode_check_result did not
/// write (truncated or extra bytes, a count beyond what is there).
CheckedScenarioResult decode_check_result(const std::string& bytes);

}  // namespace wmr
