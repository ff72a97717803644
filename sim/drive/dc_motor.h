#pragma once

#include <utility>

#include "sim/drive/motor_config.h"

namespace wmr {

/// A permanent-magnet DC motor driving one wheel through a rigid gearbox of ratio N
/// (motor turns per wheel turn, efficiency 1). With the wheel speed w_w [rad/s] and the
/// motor speed w_m = N w_w:
///
///   L di/dt = V - R i - k_e w_m        (armature; L = 0: i = (V - k_e w_m) / R)
///   |V| <= V_supply,  |i| <= I_max     (driver supply and current limit)
///   V = 0 while |V_cmd| < V_db         (the driver's dead band, 0 by default)
///   tau_w = N k_t i - b w_w - tau_c sat(w_w / w_s)     (torque at the wheel)
///
/// b is viscous and tau_c Coulomb friction, both referred to the wheel. The Coulomb term
/// is regularised over |w_w| < w_s = kCoulombSmoothingSpeed so that an explicitly stepped
/// wheel at rest does not chatter between +tau_c and -tau_c; its slope tau_c / w_s must
/// stay well below I_wheel / dt (0.1 N m / 0.01 rad/s = 10 N m s/rad against 80 for the
/// paper's wheel at 1 kHz).
///
/// With L > 0 the current is advanced by the exact solution for V and w_m held over the
/// step, i(t + dt) = i_ss + (i(t) - i_ss) exp(-R dt / L), i_ss = (V - k_e w_m) / R,
/// so any dt is stable. The current limit is applied after the update (an ideal
/// current-limiting driver).
///
/// At constant V with L = 0 and a rigid load of inertia J (w_w > w_s) the wheel speed is
/// first order: J w_w' = N k_t (V - k_e N w_w) / R - b w_w - tau_c, i.e.
///   B = N^2 k_t k_e / R + b,  w_ss = (N k_t V / R - tau_c) / B,  T = J / B.
class DcMotor {
 public:
  /// Below this wheel speed [rad/s] Coulomb friction ramps linearly through zero.
  static constexpr double kCoulombSmoothingSpeed = 0.01;

  /// Throws std::invalid_argument (naming the field and value) when a parameter is out
  /// of the range MotorConfig documents.
  explicit DcMotor(const MotorConfig& config);

  /// Advances the armature by dt [s] > 0 with the commanded voltage [V] (clamped to the
  /// supply, 0 inside the dead band) at the present wheel speed [rad/s]; returns the
  /// torque on the wheel [N m].
  double step(double commanded_voltage, double wheel_speed, double dt);

  double voltage() const { return voltage_; }
  double current() const { return current_; }
  double wheel_torque() const { return wheel_torque_; }

  /// The armature voltages [V] that keep the static current (L = 0) inside the limit at
  /// this wheel speed [rad/s]: k_e N w -/+ R I_max, clipped to the supply. A driver that
  /// stays inside them never asks for more torque than the current limit gives.
  std::pair<double, double> usable_voltage(double wheel_speed) const;

  /// B [N m s/rad]: the wheel torque lost per rad/s of wheel speed (back-EMF + viscous).
  double speed_damping() const;
  /// N k_t / R [N m / V]: the stall torque per volt at the wheel (before the current limit).
  double torque_per_volt() const;

  /// Slopes of the last step()'s torque, for an implicit coupling of the motor to the
  /// wheel it drives (0 before the first step). With decay = exp(-R dt / L) (0 for L = 0):
  ///
  ///   d tau_w / d w_w = -N k_t (1 - decay) k_e N / R      (0 when the current limit held)
  ///                     - b - tau_c / w_s                  (the last only for |w_w| < w_s)
  ///
  /// in N m s/rad, always <= 0, at the voltage held over the step.
  double torque_speed_slope() const { return torque_speed_slope_; }
  /// d tau_w / d V_cmd = N k_t (1 - decay) / R [N m / V], >= 0: 0 when the commanded
  /// voltage was clamped to the supply or the current limit held.
  double torque_voltage_slope() const { return torque_voltage_slope_; }

 private:
  MotorConfig config_;
  double voltage_{0.0};               // armature voltage applied this step [V]
  double current_{0.0};               // armature current [A]
  double wheel_torque_{0.0};          // torque delivered to the wheel [N m]
  double torque_speed_slope_{0.0};    // d tau_w / d w_w of the last step [N m s/rad]
  double torque_voltage_slope_{0.0};  // d tau_w / d V_cmd of the last step [N m / V]
};

}  // namespace wmr
