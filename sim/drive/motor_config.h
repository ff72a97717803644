#pragma once

namespace wmr {

/// A DC motor with gearbox and its wheel-speed PI driver (one per drive wheel); the
/// equations are in this file and sim/drive/wheel_speed_driver.h.
///
/// Defaults: a 24 V gearmotor of about 200 W for the paper robot (34 kg, r = 0.085 m).
/// - Top speed: no-load wheel speed V / (k_e N) = 24 rad/s (2.04 m/s) against the
///   paper's 1.5 m/s = 17.65 rad/s; holding 17.65 rad/s takes 17.6 V of back-EMF, so
///   6.4 V (27 %) stay for acceleration and load: at 1.5 m/s the motor can still give
///   the full current-limited 10 N m per wheel (tests: physics_wheel_speed_driver_test).
/// - Current limit 10 A: 10 N m per wheel, about 70 N at the contact once the
///   wheel's own inertia is fed, just under the 75 N that mu = 0.8 (the default ground)
///   carries on a drive wheel's 94 N. A full set-point step from rest therefore
///   accelerates at ~4 m/s^2 without spinning the wheels on default ground; at 20 A every
///   step the controller makes at start-up would spin them.
/// - Driver gains kp = 5, ki = 50: the driven wheel sees
///   J w' = (N k_t / R) V - B w with B = N^2 k_t k_e / R = 2 N m s/rad and J ~ 0.2 kg m^2
///   (wheel + half the robot's mass at r^2); the PI zero ki / kp = 10 rad/s sits on the
///   open-loop pole B / J, leaving a closed loop of time constant
///   J / (B + kp N k_t / R) ~ 0.017 s, well inside the paper's 0.1 s
///   control period; at 1 kHz the fastest pole (a wheel in the air, J = 0.08) stays at
///   0.14 rad per sample.
/// - Rotor inertia 2.5e-5 kg m^2: a mechanical time constant J_r R / (k_t k_e) of 5 ms, as
///   brushed gearmotors of this size have; reflected to the wheel N^2 J_r = 0.01 kg m^2.
struct MotorConfig {
  double resistance{0.5};          // armature resistance R [ohm], > 0
  double inductance{0.0};          // armature inductance L [H], >= 0 (0: current is static)
  double torque_constant{0.05};    // k_t [N m / A], > 0
  double back_emf_constant{0.05};  // k_e [V s / rad], > 0
  double gear_ratio{20.0};         // motor turns per wheel turn [-], > 0
  double supply_voltage{24.0};     // |V| limit [V], > 0
  double current_limit{10.0};      // |I| limit [A], > 0 (sized to traction, see above)
  double viscous_friction{0.01};   // at the wheel [N m s / rad], >= 0
  double coulomb_friction{0.1};    // at the wheel [N m], >= 0
  double driver_rate{1000.0};      // PI driver update rate [Hz], > 0
  double driver_kp{5.0};           // proportional gain [V / (rad/s) of wheel speed], >= 0
  double driver_ki{50.0};          // integral gain [V / rad of wheel angle], >= 0
  double dead_band{0.0};           // |V| below it gives 0 V at the armature [V], >= 0
  double rotor_inertia{2.5e-5};    // rotor about the motor shaft J_r [kg m^2], >= 0; each
                                   // drive wheel carries N^2 J_r more about its axle
                                   // (reflected through the gears, as MuJoCo's armature)
};

}  // namespace wmr
