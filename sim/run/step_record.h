#pragma once

#include <optional>

#include "controller/differential_drive.h"
#include "controller/reference_trajectory.h"
#include "controller/tracking_controller.h"
#include "controller/tracking_error.h"

namespace wmr {

struct PlantState;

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
  bool saturated{false};     // the limits clipped the latest command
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

}  // namespace wmr
