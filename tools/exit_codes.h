#pragma once

#include "sim/run_loop.h"

namespace wmr {

/// Process exit codes (DESIGN.md "Interface contract").
enum ExitCode : int {
  kExitOk = 0,
  kExitThresholdMissed = 1,
  kExitBadInput = 2,
  kExitDiverged = 3,
  kExitInternalError = 4,
  kExitInterrupted = 130,
};

/// The exit code a run's final status maps to.
int exit_code_for(RunStatus status);

}  // namespace wmr
