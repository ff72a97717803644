#include "sim/run/run_status.h"

#include <array>

namespace wmr {
namespace {

// In the order of RunStatus.
constexpr std::array<RunStatusFacts, 11> kFacts{{
    {RunStatus::kOk, "ok", kExitOk, "pass", "ok", JunitKind::kPassed, true},
    {RunStatus::kThresholdMissed, "threshold_missed", kExitThresholdMissed, "FAIL", "fail",
     JunitKind::kFailure, true},
    {RunStatus::kDiverged, "diverged", kExitDiverged, "DIVERGED", "diverged", JunitKind::kError,
     false},
    // A tracking failure, not a numerical one: the metrics describe the whole run.
    {RunStatus::kLostPath, "lost_path", kExitDiverged, "FAIL", "fail", JunitKind::kFailure, true},
    {RunStatus::kInterrupted, "interrupted", kExitInterrupted, "ERROR", "error", JunitKind::kError,
     false},
    {RunStatus::kBadInput, "bad_input", kExitBadInput, "ERROR", "error", JunitKind::kError, false},
    {RunStatus::kOutputError, "output_error", kExitOutputFailed, "ERROR", "error",
     JunitKind::kError, false},
    {RunStatus::kControllerError, "controller_error", kExitInternalError, "ERROR", "error",
     JunitKind::kError, false},
    {RunStatus::kInternalError, "internal_error", kExitInternalError, "ERROR", "error",
     JunitKind::kError, false},
    {RunStatus::kError, "error", kExitInternalError, "ERROR", "error", JunitKind::kError, false},
    {RunStatus::kCrashed, "crashed", kExitInternalError, "ERROR", "error", JunitKind::kError,
     false},
}};

constexpr bool facts_in_enum_order() {
  for (std::size_t i = 0; i < kFacts.size(); ++i) {
    if (static_cast<std::size_t>(kFacts[i].status) != i) return false;
  }
  return true;
}
static_assert(facts_in_enum_order(), "kFacts must list RunStatus in its order");

int severity(int code) {
  switch (code) {
    case kExitOk:
      return 0;
    case kExitThresholdMissed:
      return 1;
    case kExitDiverged:
      return 2;
    case kExitBadInput:
      return 3;
    case kExitOutputFailed:
      return 4;
    case kExitInterrupted:
      return 6;
    default:
      return 5;  // kExitInternalError and anything unexpected
  }
}

}  // namespace

const RunStatusFacts& facts_of(RunStatus status) {
  return kFacts[static_cast<std::size_t>(status)];
}

const char* to_string(RunStatus status) { return facts_of(status).name; }

std::optional<RunStatus> parse_run_status(std::string_view name) {
  for (const RunStatusFacts& f : kFacts) {
    if (name == f.name) return f.status;
  }
  return std::nullopt;
}

int exit_code_for(RunStatus status) { return facts_of(status).exit_code; }

int worse_exit_code(int a, int b) { return severity(b) > severity(a) ? b : a; }

}  // namespace wmr
