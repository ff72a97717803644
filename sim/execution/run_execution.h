#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/outputs/summary_writer.h"
#include "sim/run/expectations.h"
#include "sim/run/metrics.h"
#include "sim/run/simulation.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// What one executed run produced.
struct RunOutcome {
  RunResult result;  // status includes kThresholdMissed when an expectation failed
  Metrics metrics;
  std::vector<ExpectationResult> checks;
  double wall_time{0.0};  // [s]
};

/// Runs a loaded scenario: builds its plant, reference and law, steps it with the
/// metrics (and `extra_observers`, e.g. frames) watching, and applies its `expect:`.
/// Every command that runs scenarios (run, check, compare, sweep) goes through here.
/// With a non-empty `out` it writes log.csv and summary.json there (created when
/// missing), each atomically; with an empty one it writes nothing (a sweep's metrics
/// only). Throws InputError when the plant cannot be built and OutputError when the
/// outputs cannot be written; nothing is created under `out` in either case before
/// the run.
/// `controller`, when given, runs instead of the scenario's own law (a law the caller
/// brings, e.g. from Python); a law that throws ends the run with ControllerError.
RunOutcome execute_run(const Scenario& scenario, const std::filesystem::path& out,
                       std::span<RunObserver* const> extra_observers = {},
                       const std::atomic<bool>* stop = nullptr,
                       std::unique_ptr<TrackingController> controller = nullptr);

/// The scenario's Simulation: its plant, reference and law (or `controller` instead)
/// built, nothing observing.
std::unique_ptr<Simulation> make_simulation(
    const Scenario& scenario, std::unique_ptr<TrackingController> controller = nullptr);

/// What a user should know of a loaded scenario before it runs, one line each: its robot's
/// load warnings (RobotModel::warnings), then the drive-joint limits that cap the wheels
/// below what the scenario needs (drive_limit_warnings).
std::vector<std::string> load_warnings(const Scenario& scenario);

/// The names summary.json and reports give a scenario's run.
RunDescription describe_run(const Scenario& scenario);

}  // namespace wmr
