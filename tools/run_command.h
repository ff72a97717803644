#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sim/scenario.h"

namespace wmr {

/// Options of `wmrsim run`.
struct RunOptions {
  std::filesystem::path scenario;
  std::optional<std::filesystem::path> out;  // default: out/<scenario name>
  std::optional<PlantMode> mode;
  bool allow_huge{false};
  bool quiet{false};
};

/// Process exit codes (DESIGN.md "Interface contract").
enum ExitCode : int {
  kExitOk = 0,
  kExitThresholdMissed = 1,
  kExitBadInput = 2,
  kExitDiverged = 3,
  kExitInternalError = 4,
  kExitInterrupted = 130,
};

/// Runs one scenario, writes its outputs and prints a report; returns the exit code.
/// Errors are printed to stderr as "wmrsim: error: ...".
int run_command(const RunOptions& options);

}  // namespace wmr
