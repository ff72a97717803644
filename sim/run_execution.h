#pragma once

#include <atomic>
#include <filesystem>
#include <span>
#include <vector>

#include "sim/expectations.h"
#include "sim/run_loop.h"
#include "sim/scenario.h"

namespace wmr {

/// What one executed run produced.
struct RunOutcome {
  RunResult result;  // status includes kThresholdMissed when an expectation failed
  std::vector<ExpectationResult> checks;
  double wall_time{0.0};  // [s]
};

/// Runs a loaded scenario and writes log.csv and summary.json into `out` (created when
/// missing), each atomically. `extra_observers` see every record too (e.g. frames).
/// Throws InputError when the plant cannot be built and OutputError when the outputs
/// cannot be written; nothing is created under `out` in either case before the run.
RunOutcome execute_run(const Scenario& scenario, const std::filesystem::path& out,
                       std::span<RunObserver* const> extra_observers = {},
                       const std::atomic<bool>* stop = nullptr);

}  // namespace wmr
