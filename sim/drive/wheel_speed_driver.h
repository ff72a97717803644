#pragma once

namespace wmr {

/// A discrete PI wheel-speed driver, run every `period` seconds (default 1 kHz):
///
///   e[k] = w_ref[k] - w[k]                               [rad/s]
///   u[k] = k_ff w_ref[k] + k_p e[k] + k_i z[k+1],  z[k+1] = z[k] + e[k] T
///                                                        (z: integrated error [rad])
///
/// k_ff w_ref is a speed feed-forward: with k_ff = k_e N (the motor's back-EMF at the
/// wheel, as PhysicsPlant sets it) it supplies the steady voltage, so the integral only
/// carries the friction torque and does not have to refill after a saturated step (with
/// k_ff = 0 it refills with time constant k_p / k_i, a slow tail after every step).
///   V[k] = clamp(u[k], V_lo[k], V_hi[k])                 [V], held until the next update
///
/// The window [V_lo, V_hi] is what the actuator can use now: the supply, [-V_max, V_max],
/// or narrower when the caller knows more (PhysicsPlant passes the voltages that keep the
/// motor inside its current limit, DcMotor::usable_voltage; without that the integral
/// winds up while the current limit, not the voltage, holds the motor back, and a 0.5 m/s
/// step overshoots by 13 %).
/// Anti-windup by conditional integration: when u[k] would leave the window and e[k]
/// pushes further in that direction, z is not advanced, so the integral never stores
/// more than the output can use and a saturated step does not overshoot on release.
class WheelSpeedDriver {
 public:
  /// kp [V / (rad/s)] >= 0, ki [V / rad] >= 0, voltage_limit [V] > 0, period T [s] > 0,
  /// feedforward k_ff [V / (rad/s)] >= 0. Throws std::invalid_argument naming the bad value.
  WheelSpeedDriver(double kp, double ki, double voltage_limit, double period,
                   double feedforward = 0.0);

  /// One driver update: returns the voltage command [V] for the set-point and measured
  /// wheel speed [rad/s].
  double update(double setpoint, double measured);
  /// The same with the usable window [voltage_low, voltage_high] (REQUIRES low <= high),
  /// itself clipped to the supply.
  double update(double setpoint, double measured, double voltage_low, double voltage_high);
  /// The same with the proportional term on `measured` and the integral on the error of
  /// `integrated` instead: an implicit coupling evaluates the proportional term at the
  /// wheel's predicted end-of-step speed (for stability) while the integral must
  /// accumulate what the encoder sampled, or a steady load torque tau would leave the wheel
  /// off its set-point by the prediction's own tau dt / J.
  double update(double setpoint, double measured, double integrated, double voltage_low,
                double voltage_high);

  double voltage() const { return voltage_; }
  double period() const { return period_; }
  /// d V / d w (measured) of the last update [V s/rad], <= 0 (0 before the first one):
  /// -(k_p + k_i T) when the integral advanced on `measured`, -k_p when anti-windup held
  /// it or it advanced on a separate `integrated` speed, 0 when the output was clamped to
  /// the window. For an implicit coupling of driver, motor and wheel.
  double speed_gain() const { return speed_gain_; }

 private:
  double kp_;               // [V / (rad/s)]
  double ki_;               // [V / rad]
  double voltage_limit_;    // [V]
  double period_;           // [s]
  double feedforward_;      // k_ff [V / (rad/s)]
  double integral_{0.0};    // integrated speed error z [rad]
  double voltage_{0.0};     // last command [V]
  double speed_gain_{0.0};  // d voltage_ / d measured of the last update [V s/rad]
};

}  // namespace wmr
