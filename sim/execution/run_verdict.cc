#include "sim/execution/run_verdict.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace wmr {

RunVerdict::RunVerdict(const Scenario& scenario)
    : scenario_(scenario),
      metrics_(scenario.metrics.settling_tolerance),
      progress_(scenario.metrics.settling_tolerance,
                declares_large_position_error(scenario.expect)),
      urdf_limits_(scenario),
      observers_{&metrics_, &progress_, &urdf_limits_} {}

RunOutcome RunVerdict::conclude(RunResult result, const Simulation& simulation) {
  RunOutcome outcome;
  outcome.result = std::move(result);
  outcome.metrics = metrics_.finish();
  // A metric that overflowed (a huge dt or reference) cannot be trusted: never ok.
  if (outcome.result.status == RunStatus::kOk) {
    for (const auto& [name, value] : metric_values(outcome.metrics)) {
      if (std::isfinite(value)) continue;
      outcome.result.status = RunStatus::kDiverged;
      outcome.result.reason = "metric " + std::string(name) + " is not finite (" +
                              (std::isnan(value) ? "NaN" : "overflow") + ")";
      break;
    }
  }
  // A robot that never followed its path gives figures of no tracking at all: never ok.
  if (outcome.result.status == RunStatus::kOk) {
    if (std::optional<std::string> problem = progress_.problem()) {
      outcome.result.status = RunStatus::kLostPath;
      outcome.result.reason = std::move(*problem);
    }
  }
  if (outcome.result.status == RunStatus::kDiverged ||
      outcome.result.status == RunStatus::kLostPath) {
    if (const std::string hint = simulation.plant_failure_hint(); !hint.empty()) {
      outcome.result.reason += "; " + hint;
    }
  }
  outcome.checks = evaluate_expectations(scenario_.expect, outcome.metrics);
  if (outcome.result.status == RunStatus::kOk && !all_passed(outcome.checks)) {
    outcome.result.status = RunStatus::kThresholdMissed;
  }
  // A failed run says whether the URDF's limits held the wheels back: a leftover velocity
  // limit otherwise shows only as a robot that never reached its path.
  if (outcome.result.status != RunStatus::kOk && outcome.result.status != RunStatus::kInterrupted) {
    if (const std::optional<std::string> held = urdf_limits_.report()) {
      outcome.result.reason += (outcome.result.reason.empty() ? "" : "; ") + *held;
    }
  }
  return outcome;
}

}  // namespace wmr
