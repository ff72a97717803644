#pragma once

#include <array>
#include <span>

#include "sim/execution/drive_joint_limits.h"
#include "sim/execution/run_execution.h"
#include "sim/run/metrics_observer.h"
#include "sim/run/path_progress.h"

namespace wmr {

/// What decides how a run ended beyond the simulation's own status: a metric that is not
/// finite (an overflow is never ok: diverged), a robot that never followed, never reached
/// or ended far from its path (lost_path), the scenario's `expect:` (threshold_missed), and
/// on a failed run whether the URDF's drive limits held the wheels back. Watches the run as
/// observers; one for execute_run and for a run the Python module steps, so that neither
/// ends `ok` where the other would not.
class RunVerdict {
 public:
  explicit RunVerdict(const Scenario& scenario);
  RunVerdict(const RunVerdict&) = delete;
  RunVerdict& operator=(const RunVerdict&) = delete;

  /// The observers the run must be stepped with.
  std::span<RunObserver* const> observers() const { return observers_; }

  /// The outcome of a run that ended with `result` (wall time left 0).
  RunOutcome conclude(RunResult result, const Simulation& simulation);

 private:
  const Scenario& scenario_;
  MetricsObserver metrics_;
  PathProgressObserver progress_;
  UrdfLimitObserver urdf_limits_;
  std::array<RunObserver*, 3> observers_;
};

}  // namespace wmr
