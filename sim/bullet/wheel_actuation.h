#pragma once

#include <vector>

#include "controller/differential_drive.h"
#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/drive/dc_motor.h"
#include "sim/drive/motor_config.h"
#include "sim/drive/wheel_speed_driver.h"

class btMultiBody;

namespace wmr {

/// One driven wheel: its joint, motor and driver.
struct DrivenWheel {
  DriveWheelLink link;
  DcMotor motor;
  WheelSpeedDriver driver;
  double inertia{0.0};         // of the wheel body about its axle [kg m^2]
  double torque_bound{0.0};    // N k_t I_max + tau_c: no motor torque is larger [N m]
  double viscous{0.0};         // viscous friction at the wheel, the motor's and the joint's
                               // URDF damping [N m s/rad]
  double applied_torque{0.0};  // this step, forward positive [N m]
};

/// Throws InputError when `motors` cannot make a DcMotor (checked before the robot is
/// built: the build reflects the motor's rotor inertia onto the drive wheels).
void check_motor_config(const MotorConfig& motors);

/// The drive train's action on the robot: every drive wheel's motor and PI wheel-speed
/// driver, and the joint torque they apply each step (PhysicsPlant's header lists the
/// three actuation modes). The torque is implicit in the motor's damping (apply()). A drive
/// joint's URDF <dynamics damping> adds to its motor's viscous friction b (so it is in the
/// wheel's torque and in that implicit solve); its <dynamics friction> is JointDynamics'.
class WheelActuation {
 public:
  enum class Mode { kWheelSpeed, kVoltage, kTorque };

  /// A motor and a driver per drive wheel of `robot`, updated every
  /// round(1 / (driver_rate dt)) steps. Throws InputError for a bad motor or driver.
  WheelActuation(const MotorConfig& motors, double dt, const UrdfMultibody& robot);

  void set_wheel_speed_setpoints(const WheelSpeeds& setpoints);
  void set_motor_voltages(double left, double right);
  void set_joint_torques(double left, double right);

  /// Adds each drive wheel's joint torque for physics step `step` (its motor and driver
  /// advance by one step).
  void apply(btMultiBody& body, long step);

  const std::vector<DrivenWheel>& wheels() const { return wheels_; }
  /// False in the bare torque mode, where no motor turns the wheels.
  bool motors_on() const { return mode_ != Mode::kTorque; }

 private:
  double drive_torque(DrivenWheel& wheel, double speed, double sampled, bool driver_update,
                      double* slope) const;

  double dt_;
  std::vector<DrivenWheel> wheels_;
  long driver_steps_{1};  // physics steps per driver update
  Mode mode_{Mode::kWheelSpeed};
  WheelSpeeds setpoints_;      // [rad/s]
  double voltage_cmd_l_{0.0};  // [V]
  double voltage_cmd_r_{0.0};
  double torque_cmd_l_{0.0};  // [N m] per wheel
  double torque_cmd_r_{0.0};
};

/// A drive wheel's joint speed, forward positive [rad/s].
double forward_speed(const btMultiBody& body, const DrivenWheel& wheel);

}  // namespace wmr
