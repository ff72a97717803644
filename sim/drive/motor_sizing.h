#pragma once

#include <optional>

#include "sim/drive/motor_config.h"

namespace wmr {

/// What size_motors needs to know about a robot. Every field is required (no defaults
/// that could pass for a robot).
struct MotorSizingInput {
  double mass{};           // whole robot [kg], > 0
  double wheel_radius{};   // drive wheel radius r [m], > 0
  double wheel_inertia{};  // one drive wheel about its axle J_w [kg m^2], > 0
  int drive_wheels{};      // driven wheels n [-], >= 1 (2: differential drive, 4 or 6: skid steer)
  double max_wheel_speed{};  // fastest wheel speed the command limits ask, w_max [rad/s], > 0
                             // ((v_max + w_max b / 2) / r, computed by the caller)
  double friction{};         // ground friction coefficient mu [-], > 0 (the traction limit)
  std::optional<double> effort_limit;    // URDF <limit effort> of the drive joint [N m], > 0
  std::optional<double> velocity_limit;  // URDF <limit velocity> [rad/s], > 0
  double dt{};                           // physics step [s], > 0
};

/// Sizes one drive wheel's DC motor and PI driver (MotorConfig) to a robot, in the style
/// of the paper defaults (MotorConfig's comment): a 24 V supply, k_t = k_e = 0.05, L = 0,
/// the driver at 1000 Hz. With g = 9.81 m/s^2:
///
/// 1. No-load wheel speed w_nl = V / (k_e N) = 1.35 w_max, so the command limits keep 26 %
///    of the supply for acceleration and load. A URDF velocity limit below 1.35 w_max
///    replaces it; one below w_max too, and then the robot cannot reach its command
///    limits (callers compare no_load_wheel_speed() with w_max and warn). Sets N.
/// 2. Peak wheel torque tau_pk = N k_t I_max = min(0.9 mu m g r / n, URDF effort): 10 %
///    under the traction limit of an equal share of the weight (the paper default's 10 N m
///    against 11.3 N m). Sets I_max. A robot whose wheels carry less than that share
///    while it accelerates (weight moved onto a rear axle, m a h / L, or onto a caster) can
///    still spin them briefly on a full step: measured, the skid steer's front wheels at
///    slip 0.4 for 0.14 s on an 8 rad/s step, the mini robot's at 0.96 on 15 rad/s.
/// 3. Stall current V / R = 4.8 I_max, the default's 48 A / 10 A: at w_max the back-EMF
///    takes V / 1.35 = 74 % of the supply and R I_max = V / 4.8 = 21 % stays below the
///    26 % left, so the full current-limited torque is there up to
///    (1 - 1 / 4.8) w_nl = 1.07 w_max. Sets R; the motor's own damping is then
///    B_m = N^2 k_t k_e / R = 4.8 tau_pk / w_nl. The rotor: a mechanical time constant
///    J_r R / (k_t k_e) of 5 ms, so its inertia at the wheel is N^2 J_r = 5 ms * B_m, and
///    the wheel's axle carries J_a = J_w + N^2 J_r.
/// 4. Friction: viscous b = 0.01 tau_pk / w_max (1 % of the peak torque at w_max);
///    Coulomb tau_c = 0.01 tau_pk, capped so that its regularisation slope
///    tau_c / w_s <= J_a / (8 dt) (DcMotor header; the default's 10 against 80).
/// 5. Driver: the wheel carries J_eff = J_a + m r^2 / n, so J_eff w' = (N k_t / R) V - B w
///    with B = B_m + b has the open-loop time constant T_ol = J_eff / B. The PI zero
///    k_i / k_p = B / J_eff sits on that pole (as in the default), which leaves a first-order
///    closed loop T_cl = J_eff / (B + k_p N k_t / R), and
///      T_cl = min(20 ms, T_ol / 1.5),  k_p = (J_eff / T_cl - B) R / (N k_t),
///      k_i = k_p B / J_eff.
///    T_ol / 1.5 binds only for slow wheels (r w_max below ~0.75 m/s on mu = 0.8), whose
///    motor is already faster than 30 ms; it keeps k_p > 0.
///
/// Worked through (mu = 0.8, dt = 1 ms):
/// - The paper robot (m = 34 kg, r = 0.085 m, J_w = 0.072 kg m^2, b = 0.504 m, 1.5 m/s and
///   1.5 rad/s): w_max = (1.5 + 1.5 * 0.252) / 0.085 = 22.09 rad/s, w_nl = 29.83 rad/s,
///   N = 16.10; tau_pk = 0.9 * 0.8 * 34 * 9.81 * 0.085 / 2 = 10.21 N m, I_max = 12.68 A;
///   R = 0.394 ohm, B = 1.647 N m s/rad; J_r = 3.17e-5 kg m^2, N^2 J_r = 0.0082, J_a =
///   0.0802 (the paper's I_w = 0.08); J_eff = 0.2030 kg m^2, T_ol = 0.123 s, T_cl = 20 ms:
///   k_p = 4.17 V s/rad, k_i = 33.8 V/rad (the default: N = 20, 10 A, 5, 50);
///   b = 0.0046 N m s/rad, tau_c = 0.100 N m (the cap J_a w_s / (8 dt), just under 1 %).
/// - A 1 kg robot (r = 0.033 m, J_w = 2e-5 kg m^2, b = 0.16 m, 0.5 m/s and 2 rad/s):
///   w_max = 20 rad/s, w_nl = 27 rad/s, N = 17.78; tau_pk = 0.1165 N m, I_max = 0.131 A;
///   R = 38.1 ohm, B = 0.0208 N m s/rad; J_r = 3.3e-7 kg m^2, N^2 J_r = 1.04e-4 (a small
///   gearmotor's rotor outweighs its wheel five times); J_eff = 6.68e-4 kg m^2,
///   T_ol = 32.2 ms, T_cl = 20 ms: k_p = 0.542 V s/rad, k_i = 16.8 V/rad;
///   tau_c = 1.5e-4 N m (the cap; 1 % would be 1.2e-3). A full step to w_max is current
///   limited at tau_pk / J_eff = 174 rad/s^2: 90 % in ~0.1 s.
///
/// Explicit stepping: the closed loop removes J_eff / T_cl of torque per rad/s; applied
/// to a wheel in the air (J_a alone) over one step that is (J_eff / J_a) dt / T_cl: 0.13
/// for the paper robot and 0.32 for the 1 kg robot; a light wheel on a stiff motor (1.6 for
/// the 1 kg robot without its rotor) would ring step to step unless the plant couples the
/// motor implicitly (DcMotor::torque_speed_slope), as it does.
///
/// Throws std::invalid_argument naming the field and its value when an input is out of
/// the range MotorSizingInput states (NaN and infinity included).
MotorConfig size_motors(const MotorSizingInput& robot);

/// V_supply / (k_e N) [rad/s]: the wheel speed the motor reaches unloaded at full voltage.
double no_load_wheel_speed(const MotorConfig& motors);

}  // namespace wmr
