#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/run/metrics_config.h"

namespace wmr {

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

}  // namespace wmr
