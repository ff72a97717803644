#include "sim/drive/motor_sizing.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/drive/dc_motor.h"

namespace wmr {
namespace {

constexpr double kGravity = 9.81;              // [m/s^2]
constexpr double kSupplyVoltage = 24.0;        // [V], the paper default's
constexpr double kMotorConstant = 0.05;        // k_t = k_e [N m / A] = [V s / rad]
constexpr double kSpeedMargin = 1.35;          // w_nl / w_max
constexpr double kTractionShare = 0.9;         // tau_pk / (mu m g r / n)
constexpr double kStallToLimit = 4.8;          // (V / R) / I_max, the default's 48 A / 10 A
constexpr double kFrictionShare = 0.01;        // of the peak torque (viscous at w_max, Coulomb)
constexpr double kCoulombSlopeFraction = 8.0;  // tau_c / w_s <= J_w / (8 dt)
constexpr double kClosedLoopTime = 0.02;       // T_cl target [s]
constexpr double kOpenToClosedLoop = 1.5;      // T_cl <= T_ol / 1.5
constexpr double kDriverRate = 1000.0;         // [Hz]
constexpr double kMechanicalTime = 0.005;      // J_r R / (k_t k_e) [s]

void require(bool ok, const char* field, const char* rule, double value) {
  if (ok) return;
  std::ostringstream message;
  message << "motor sizing: " << field << ": must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(message.str());
}

void require_positive(double value, const char* field) {
  require(std::isfinite(value) && value > 0.0, field, "finite and > 0", value);
}

void validate(const MotorSizingInput& robot) {
  require_positive(robot.mass, "mass");
  require_positive(robot.wheel_radius, "wheel_radius");
  require_positive(robot.wheel_inertia, "wheel_inertia");
  require(robot.drive_wheels >= 1, "drive_wheels", ">= 1", robot.drive_wheels);
  require_positive(robot.max_wheel_speed, "max_wheel_speed");
  require_positive(robot.friction, "friction");
  if (robot.effort_limit) require_positive(*robot.effort_limit, "effort_limit");
  if (robot.velocity_limit) require_positive(*robot.velocity_limit, "velocity_limit");
  require_positive(robot.dt, "dt");
}

}  // namespace

MotorConfig size_motors(const MotorSizingInput& robot) {
  validate(robot);
  const double n = static_cast<double>(robot.drive_wheels);
  const double r = robot.wheel_radius;
  MotorConfig motors;
  motors.supply_voltage = kSupplyVoltage;
  motors.torque_constant = kMotorConstant;
  motors.back_emf_constant = kMotorConstant;
  motors.inductance = 0.0;
  motors.driver_rate = kDriverRate;

  // 1. Gear ratio from the no-load speed, the URDF velocity limit taking over below it.
  double no_load_speed = kSpeedMargin * robot.max_wheel_speed;  // w_nl [rad/s]
  if (robot.velocity_limit) no_load_speed = std::min(no_load_speed, *robot.velocity_limit);
  const double speed_constant = kSupplyVoltage / no_load_speed;  // k_e N [V s/rad]
  motors.gear_ratio = speed_constant / kMotorConstant;

  // 2. Current limit from the traction limit (or the URDF effort).
  double peak_torque = kTractionShare * robot.friction * robot.mass * kGravity * r / n;
  if (robot.effort_limit) peak_torque = std::min(peak_torque, *robot.effort_limit);
  motors.current_limit = peak_torque / speed_constant;  // N k_t = k_e N

  // 3. Resistance from the stall current.
  motors.resistance = kSupplyVoltage / (kStallToLimit * motors.current_limit);

  // Rotor inertia from the mechanical time constant; the wheel's axle carries N^2 J_r more.
  motors.rotor_inertia =
      kMechanicalTime * motors.torque_constant * motors.back_emf_constant / motors.resistance;
  const double axle_inertia =
      robot.wheel_inertia + motors.gear_ratio * motors.gear_ratio * motors.rotor_inertia;

  // 4. Friction, the Coulomb ramp kept well under J_w / dt.
  motors.viscous_friction = kFrictionShare * peak_torque / robot.max_wheel_speed;
  motors.coulomb_friction =
      std::min(kFrictionShare * peak_torque,
               axle_inertia * DcMotor::kCoulombSmoothingSpeed / (kCoulombSlopeFraction * robot.dt));

  // 5. PI driver: zero on the open-loop pole, closed loop T_cl.
  const double loaded_inertia = axle_inertia + robot.mass * r * r / n;  // J_eff
  const double damping = speed_constant * speed_constant / motors.resistance +
                         motors.viscous_friction;  // B [N m s/rad]
  const double open_loop_time = loaded_inertia / damping;
  const double closed_loop_time = std::min(kClosedLoopTime, open_loop_time / kOpenToClosedLoop);
  const double torque_per_volt = speed_constant / motors.resistance;  // N k_t / R
  motors.driver_kp = (loaded_inertia / closed_loop_time - damping) / torque_per_volt;
  motors.driver_ki = motors.driver_kp * damping / loaded_inertia;
  return motors;
}

double no_load_wheel_speed(const MotorConfig& motors) {
  return motors.supply_voltage / (motors.back_emf_constant * motors.gear_ratio);
}

}  // namespace wmr
