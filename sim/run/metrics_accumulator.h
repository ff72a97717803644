#pragma once

#include "controller/command_limits.h"
#include "controller/pose.h"
#include "sim/plant/plant.h"
#include "sim/run/metrics.h"

namespace wmr {

/// Accumulates Metrics over a run: from every physics step, every command and every pose
/// sample.
class MetricsAccumulator {
 public:
  /// settling_tolerance [m] > 0 (default 0.05 m).
  explicit MetricsAccumulator(double settling_tolerance);

  /// Every physics step, at time t [s] after it: the contact and motor measures.
  void add_physics_step(double t, const PlantState& state);
  /// Every control step: the command sent (after limits) and what the law reported.
  void add_command(const BodyVelocity& command, bool saturated, bool denominator_guarded);
  /// Every control step and the end of the run: the pose errors at time t [s].
  void add_pose_sample(double t, const Pose2& reference, const Pose2& truth, const Pose2& odometry);

  Metrics finish() const;

 private:
  double settling_tolerance_;
  Metrics metrics_;
  double sum_position_error_sq_{0.0};
  double sum_heading_error_sq_{0.0};
  long pose_samples_{0};
  bool has_previous_command_{false};
  BodyVelocity previous_command_;
  // The two integrations of the true velocities behind odometry_drift_floor_m.
  bool has_step_{false};
  double last_step_t_{0.0};                 // [s]
  double floor_heading_{0.0};               // [rad], the same for both
  double stepped_x_{0.0}, stepped_y_{0.0};  // straight along the step's initial heading [m]
  double arc_x_{0.0}, arc_y_{0.0};          // exact arcs [m]
};

}  // namespace wmr
