#pragma once

#include <array>
#include <string>

#include "controller/differential_drive.h"
#include "controller/pose.h"

namespace wmr {

/// What the plant reports after each physics step: ground truth and the physical
/// measures the kinematic model cannot show. The kinematic plant leaves slip, lateral
/// velocity, torques, loads and motor fields at 0 (it has no contact and no motors).
struct PlantState {
  Pose2 pose;                 // ground-truth pose of the axle centre, heading unwrapped
  double v{0.0};              // forward velocity of the axle centre, body frame [m/s]
  double w{0.0};              // yaw rate [rad/s]
  double v_lat{0.0};          // lateral velocity of the axle centre, body frame [m/s]
                              // (left side of the paper's eq. 5: -x' sin th + y' cos th)
  double wheel_angle_l{0.0};  // true drive-wheel joint angles [rad], accumulating
  double wheel_angle_r{0.0};
  double wheel_w_l{0.0};  // drive-wheel joint speeds [rad/s]
  double wheel_w_r{0.0};
  double torque_l{0.0};  // joint torques applied to the wheels this step [N m]
  double torque_r{0.0};
  double slip_l{0.0};  // longitudinal slip ratio (r w - v_x) / max(|r w|, |v_x|, eps) [-]
  double slip_r{0.0};
  double normal_force_l{0.0};  // ground normal force on each drive wheel [N]
  double normal_force_r{0.0};
  double normal_force_caster{0.0};  // on the caster [N]
  double motor_current_l{0.0};      // armature currents [A]
  double motor_current_r{0.0};
  double motor_voltage_l{0.0};  // armature voltages [V]
  double motor_voltage_r{0.0};
  double tilt{0.0};   // angle between body z and world z [rad]
  double z{0.0};      // height of the axle centre's ground point [m] (pose is its projection)
  double roll{0.0};   // of the root link, REP-103 (R = Rz(yaw) Ry(pitch) Rx(roll)) [rad]
  double pitch{0.0};  // nose up < 0 [rad]
  std::array<double, 3> disturbance_force{0.0, 0.0, 0.0};   // applied this step, world [N]
  std::array<double, 3> disturbance_torque{0.0, 0.0, 0.0};  // applied this step, world [N m]
  bool contact_l{true};                                     // drive wheel touching the ground
  bool contact_r{true};
};

/// The one part of a run that differs between modes: something that takes wheel-speed
/// set-points and advances the robot by a fixed physics step. The run loop, the
/// feedback, the controller, logging and metrics are the same for every plant.
class Plant {
 public:
  virtual ~Plant() = default;

  /// Wheel-speed set-points [rad/s], held until the next call (zero-order hold).
  virtual void set_wheel_speed_setpoints(const WheelSpeeds& setpoints) = 0;

  /// Advances the plant by one physics step (its dt is fixed at construction).
  virtual void step() = 0;

  /// The state after the last step (or the initial state before any step).
  virtual const PlantState& state() const = 0;

  /// What about the plant as built explains a run that fails (a failed run's reason names
  /// it); empty when nothing does.
  virtual std::string failure_hint() const { return {}; }
};

}  // namespace wmr
