#pragma once

#include "sim/run/simulation.h"

namespace wmr {

/// Process exit codes (README "What a run writes").
enum ExitCode : int {
  kExitOk = 0,
  kExitThresholdMissed = 1,
  kExitBadInput = 2,
  kExitDiverged = 3,
  kExitInternalError = 4,
  kExitOutputFailed = 5,  // an output could not be written: disk full, folder in use
  kExitInterrupted = 130,
};

/// The exit code a run's final status maps to.
int exit_code_for(RunStatus status);

/// The code a command that ran several scenarios exits with: the more severe of two,
/// ranked 0 < 1 (threshold missed) < 3 (diverged) < 2 (bad input) < 5 (output failed)
/// < 4 (internal error) < 130 (interrupted). A scenario that could not be checked at all (bad
/// input) hides whatever it would have shown, so it outranks a divergence; a divergence makes the
/// metrics meaningless, so it outranks a missed threshold. Unknown codes rank as 4.
int worse_exit_code(int a, int b);

}  // namespace wmr
