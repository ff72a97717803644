#include "tools/cli/exit_codes.h"

namespace wmr {

int exit_code_for(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return kExitOk;
    case RunStatus::kThresholdMissed:
      return kExitThresholdMissed;
    case RunStatus::kDiverged:
      return kExitDiverged;
    case RunStatus::kInterrupted:
      return kExitInterrupted;
  }
  return kExitInternalError;
}

namespace {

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

int worse_exit_code(int a, int b) { return severity(b) > severity(a) ? b : a; }

}  // namespace wmr
