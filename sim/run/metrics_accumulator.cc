#include "sim/run/metrics_accumulator.h"

#include <algorithm>
#include <cmath>

#include "controller/angle.h"

namespace wmr {

MetricsAccumulator::MetricsAccumulator(double settling_tolerance)
    : settling_tolerance_(settling_tolerance) {}

void MetricsAccumulator::add_physics_step(double t, const PlantState& s) {
  Metrics& m = metrics_;
  if (!has_step_) {
    has_step_ = true;
    floor_heading_ = s.pose.theta;
    stepped_x_ = arc_x_ = s.pose.x;
    stepped_y_ = arc_y_ = s.pose.y;
  } else {
    const double dt = t - last_step_t_, turn = s.w * dt;
    const double c = std::cos(floor_heading_), sn = std::sin(floor_heading_);
    stepped_x_ += s.v * dt * c;
    stepped_y_ += s.v * dt * sn;
    if (std::abs(turn) > 1e-9) {
      arc_x_ += s.v / s.w * (std::sin(floor_heading_ + turn) - sn);
      arc_y_ += s.v / s.w * (c - std::cos(floor_heading_ + turn));
    } else {  // the chord of a straight arc, to second order
      arc_x_ += s.v * dt * std::cos(floor_heading_ + 0.5 * turn);
      arc_y_ += s.v * dt * std::sin(floor_heading_ + 0.5 * turn);
    }
    floor_heading_ += turn;
    m.odometry_drift_floor_m = std::hypot(stepped_x_ - arc_x_, stepped_y_ - arc_y_);
  }
  last_step_t_ = t;
  m.max_lateral_velocity_mps = std::max(m.max_lateral_velocity_mps, std::abs(s.v_lat));
  m.max_slip_ratio = std::max({m.max_slip_ratio, std::abs(s.slip_l), std::abs(s.slip_r)});
  m.max_motor_current_a =
      std::max({m.max_motor_current_a, std::abs(s.motor_current_l), std::abs(s.motor_current_r)});
  m.max_wheel_torque_nm =
      std::max({m.max_wheel_torque_nm, std::abs(s.torque_l), std::abs(s.torque_r)});
}

void MetricsAccumulator::add_command(const BodyVelocity& command, bool saturated,
                                     bool denominator_guarded) {
  if (has_previous_command_) {
    metrics_.control_total_variation +=
        std::abs(command.v - previous_command_.v) + std::abs(command.w - previous_command_.w);
  }
  previous_command_ = command;
  has_previous_command_ = true;
  if (saturated) metrics_.saturated_steps += 1.0;
  if (denominator_guarded) metrics_.guarded_denominator_steps += 1.0;
}

void MetricsAccumulator::add_pose_sample(double t, const Pose2& reference, const Pose2& truth,
                                         const Pose2& odometry) {
  Metrics& m = metrics_;
  const double position_error = std::hypot(reference.x - truth.x, reference.y - truth.y);
  const double heading_error = std::abs(wrap_angle(reference.theta - truth.theta));
  const double drift = std::hypot(odometry.x - truth.x, odometry.y - truth.y);
  sum_position_error_sq_ += position_error * position_error;
  sum_heading_error_sq_ += heading_error * heading_error;
  ++pose_samples_;
  m.max_position_error_m = std::max(m.max_position_error_m, position_error);
  m.max_heading_error_rad = std::max(m.max_heading_error_rad, heading_error);
  m.max_odometry_drift_m = std::max(m.max_odometry_drift_m, drift);
  m.final_position_error_m = position_error;
  m.final_heading_error_rad = heading_error;
  m.odometry_drift_m = drift;
  if (position_error > settling_tolerance_) m.settling_time_s = t;
}

Metrics MetricsAccumulator::finish() const {
  Metrics m = metrics_;
  if (pose_samples_ > 0) {
    const auto n = static_cast<double>(pose_samples_);
    m.rms_position_error_m = std::sqrt(sum_position_error_sq_ / n);
    m.rms_heading_error_rad = std::sqrt(sum_heading_error_sq_ / n);
  }
  return m;
}

}  // namespace wmr
