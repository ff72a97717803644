#pragma once

#include <optional>
#include <string_view>

namespace wmr {

/// Process exit codes (tools/cli/README.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitThresholdMissed = 1,
  kExitBadInput = 2,
  kExitDiverged = 3,
  kExitInternalError = 4,
  kExitOutputFailed = 5,  // an output could not be written: disk full, folder in use
  kExitInterrupted = 130,
};

/// How a run ended: a scenario of `run` or `check`, a controller of `compare`, a row of a
/// sweep. Every output that states an outcome (the terminal line, summary.json, JUnit,
/// check.md, index.html, results.csv and the exit code) takes it from this one type.
enum class RunStatus {
  kOk,               // ran to its end, every expectation met
  kThresholdMissed,  // ran to its end, an expectation missed
  kDiverged,         // left the plant's trusted range, or a metric overflowed
  kLostPath,         // ran to its end, but never followed, never reached or ended far from its path
  kInterrupted,      // stopped by a signal
  kBadInput,         // the scenario, robot or a file it names is wrong
  kOutputError,      // an output could not be written
  kControllerError,  // the law threw or returned a non-finite command
  kInternalError,    // anything else that escaped the run
  kError,            // a sweep's run that threw (one of the four above; its message is on stderr)
  kCrashed,          // a sweep's worker that died by a signal or without its row
};

/// What a check's JUnit file makes of a status.
enum class JunitKind { kPassed, kFailure, kError };

/// The facts of one status: the only place they are written.
struct RunStatusFacts {
  RunStatus status;
  const char* name;     // as every output writes it, e.g. "threshold_missed"
  int exit_code;        // the process exit code a run ending so gives
  const char* verdict;  // the word a check's line opens with: pass, FAIL, DIVERGED, ERROR
  const char* badge;    // its class on the HTML pages: ok, fail, diverged, error
  JunitKind junit;
  bool finished;  // ran to its end: its metrics describe the whole run
};

const RunStatusFacts& facts_of(RunStatus status);

/// The name outputs write: "ok", "threshold_missed", "diverged", ...
const char* to_string(RunStatus status);

/// The status named `name` (as to_string writes it); nullopt for any other text.
std::optional<RunStatus> parse_run_status(std::string_view name);

/// The exit code a run's final status maps to.
int exit_code_for(RunStatus status);

/// The code a command that ran several scenarios exits with: the more severe of two,
/// ranked 0 < 1 (threshold missed) < 3 (diverged or lost its path) < 2 (bad input) < 5 (output
/// failed) < 4 (internal error) < 130 (interrupted). A scenario that could not be checked at all
/// (bad input) hides whatever it would have shown, so it outranks a divergence; a divergence makes
/// the metrics meaningless, so it outranks a missed threshold. Unknown codes rank as 4.
int worse_exit_code(int a, int b);

}  // namespace wmr
