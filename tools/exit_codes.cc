#include "tools/exit_codes.h"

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

}  // namespace wmr
