#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "controller/differential_drive.h"
#include "controller/reference_trajectory.h"
#include "controller/tracking_controller.h"
#include "controller/tracking_error.h"
#include "sim/divergence_monitor.h"
#include "sim/metrics.h"
#include "sim/odometry_estimator.h"
#include "sim/plant.h"
#include "sim/scenario.h"

namespace wmr {

/// Everything known at one instant of a run, handed to observers (log, frames).
struct StepRecord {
  long step{0};                      // physics step index; the record describes time t = step dt
  double t{0.0};                     // [s]
  const PlantState* plant{nullptr};  // ground truth and physical measures
  Pose2 odometry;                    // encoder odometry pose (latest control-period read)

  /// The reference at t, and the ground truth's error against it (a = 0). Computed on
  /// first use: most physics steps are seen by no observer that needs them.
  const ReferenceSample& reference() const;
  const TrackingError& error() const;

  ControllerOutput control;  // the law's latest output (unsaturated)
  BodyVelocity command;      // latest command sent to the wheels, after limits
  WheelSpeeds setpoints;     // latest wheel-speed set-points [rad/s]
  bool control_tick{false};  // the controller ran at this instant
  bool final{false};         // the last record of the run

  /// Moves the record to `step_index` at time `time` of the run that `trajectory` drives.
  void reset_to(long step_index, double time, const ReferenceTrajectory* trajectory);

 private:
  const ReferenceTrajectory* trajectory_{nullptr};
  mutable std::optional<ReferenceSample> reference_;
  mutable std::optional<TrackingError> error_;
};

/// Receives every record of a run, in order. Called on the loop's thread.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_step(const StepRecord& record) = 0;
};

enum class RunStatus { kOk, kThresholdMissed, kDiverged, kInterrupted };

struct RunResult {
  RunStatus status{RunStatus::kOk};  // kOk, kDiverged or kInterrupted (expect: is applied later)
  std::string reason;                // why the run diverged or stopped, empty when ok
  long steps{0};                     // physics steps taken
  double simulated_time{0.0};        // [s]
  Metrics metrics;
};

/// The fixed-step loop of one run: every physics step the
/// plant advances by dt; every control period h = n dt the encoders are read, the
/// controller maps (reference(t), feedback pose) to (v, w), the limits and the
/// differential drive turn that into wheel-speed set-points held until the next
/// period (zero-order hold). The plant is the only part that differs between modes.
class Simulation {
 public:
  /// REQUIRES: a validated scenario and the plant built for it.
  Simulation(const Scenario& scenario, std::unique_ptr<Plant> plant);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs to the scenario's duration, or until the state diverges or `stop` becomes
  /// true (checked every step). Observers see one record per physics step, then a
  /// final record at the end time.
  RunResult run(std::span<RunObserver* const> observers, const std::atomic<bool>* stop = nullptr);

 private:
  void control_step(StepRecord& record);

  const Scenario& scenario_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<ReferenceTrajectory> reference_;
  std::unique_ptr<TrackingController> controller_;
  DifferentialDrive drive_;
  double wheel_speed_limit_;  // [rad/s]
  OdometryEstimator odometry_;
  DivergenceMonitor divergence_;
  MetricsAccumulator metrics_;
};

/// Physics steps in the scenario's duration: round(duration / dt).
long total_steps(const Scenario& scenario);
/// Physics steps per control period: round(period / dt).
long steps_per_control_period(const Scenario& scenario);

}  // namespace wmr
