#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controller/command_limits.h"
#include "controller/pose.h"
#include "sim/plant/plant.h"

namespace wmr {

struct MetricsConfig {
  double settling_tolerance{0.05};  // position error that counts as settled [m], > 0
};

/// The summary metrics of a run, all defined here. Position and heading errors are
/// those of the ground-truth pose against the reference pose at the same time
/// (e_p = |p_ref - p|, e_theta = wrap(theta_ref - theta)), sampled at every control
/// step and at the end of the run.
struct Metrics {
  double rms_position_error_m{0.0};     // sqrt(mean e_p^2) over the samples
  double max_position_error_m{0.0};     // max e_p over the samples
  double final_position_error_m{0.0};   // e_p at the end of the run
  double rms_heading_error_rad{0.0};    // sqrt(mean e_theta^2)
  double max_heading_error_rad{0.0};    // max |e_theta|
  double final_heading_error_rad{0.0};  // |e_theta| at the end of the run
  // Time of the last sample whose e_p exceeds the settling tolerance (0 when none
  // does): after it the robot stays within the tolerance for the rest of the run.
  // Equals the end time when the run ends outside the tolerance.
  double settling_time_s{0.0};
  double max_lateral_velocity_mps{0.0};  // max |v_lat| over every physics step
  double max_slip_ratio{0.0};            // max |slip| of either drive wheel, every step
  double odometry_drift_m{0.0};          // |p_odom - p| at the end of the run
  double max_odometry_drift_m{0.0};      // max |p_odom - p| over the samples
  // The share of odometry_drift_m that the time step alone makes: the end distance between
  // the true body velocities (v, w) of every physics step integrated as the plant steps
  // them (straight along the step's initial heading, semi-implicit Euler) and as exact arcs
  // (as odometry integrates encoder counts). About |v w| dt^2 / 2 a step; a drift well above
  // it is slip or encoder error, not numerics.
  double odometry_drift_floor_m{0.0};
  // Sum over control steps k >= 1 of |v[k] - v[k-1]| + |w[k] - w[k-1]| of the command
  // sent to the wheels (after limits): how much the law chatters.
  double control_total_variation{0.0};
  double saturated_steps{0.0};            // control steps whose command was clipped
  double guarded_denominator_steps{0.0};  // control steps with a guarded denominator
  double max_motor_current_a{0.0};        // max |armature current| of either motor
  double max_wheel_torque_nm{0.0};        // max |joint torque| on either drive wheel
};

/// Metric names and values in a fixed order (the order of summary.json).
std::vector<std::pair<std::string_view, double>> metric_values(const Metrics& metrics);
/// Every metric name, in the same order.
const std::vector<std::string>& metric_names();

/// Accumulates Metrics over a run.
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
