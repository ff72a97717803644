#pragma once

#include <optional>
#include <string>

namespace wmr {

struct PlantState;

/// Decides when a simulation has left the physically meaningful regime: a NaN or inf
/// in the state, a tilt over 45 degrees (the robot is flipping), a drive wheel whose
/// speed chatters, or both drive wheels off the ground for 0.5 s.
///
/// Chatter: with the step-to-step change of a wheel speed d_k = w_k - w_{k-1} [rad/s], a
/// change is large when |d_k| > max(1 rad/s, 0.05 max(|w_k|, |w_{k-1}|)), and step k
/// reverses when d_k and d_{k-1} are both large and of opposite sign. kChatterSteps = 10
/// consecutive reversals (11 large changes, alternating) is a diverged run.
///
/// Why: a change that flips sign every step is an oscillation at the Nyquist frequency
/// 1 / (2 dt) (500 Hz at 1 kHz), which no resolved physical motion has; it is the
/// signature of an explicitly stepped stiff loop whose per-step gain D dt / J passes 1
/// (a motor on a light wheel). The thresholds keep healthy runs out:
/// - 1 rad/s per step is over 4x what traction can do to a rolling wheel at 1 kHz
///   (mu g / r dt = 0.8 * 9.81 / 0.033 * 1e-3 = 0.24 rad/s for a 33 mm wheel), and far
///   over solver noise at rest (~1e-3 rad/s); 5 % of the speed scales it for fast wheels.
/// - A PI step response settles with at most a few reversals spaced by its time constant
///   (15-30 ms), never one per step; a single reversal of direction is one sign change of
///   w, not of d; a bump over a patch rings for a few steps; a stiff but stable loop
///   (per-step pole at -0.5) rings out below 1 rad/s within about 5 steps from 20 rad/s.
/// A loop sustaining the alternation for 10 steps (10 ms at 1 kHz) is unstable or close
/// to it: ringing down from 20 rad/s, a per-step pole of -0.75 fires, -0.7 does not.
/// The kinematic plant reports its set-points as wheel speeds; those change once per
/// control period, so only a command alternating every physics step would trip this.
class DivergenceMonitor {
 public:
  /// dt: the physics step [s] > 0.
  explicit DivergenceMonitor(double dt);

  /// The reason the state after `step` diverged, or nothing while it is sound.
  std::optional<std::string> check(const PlantState& state, long step);

  static constexpr double kMaxTilt = 0.7853981633974483;  // 45 degrees [rad]
  static constexpr double kMaxAirborneTime = 0.5;         // [s]
  static constexpr int kChatterSteps = 10;                // consecutive reversals [-]
  static constexpr double kChatterMinChange = 1.0;        // [rad/s per step]
  static constexpr double kChatterRelativeChange = 0.05;  // of the wheel speed [-]

 private:
  /// One wheel's recent speeds, for the chatter test.
  struct ChatterTracker {
    bool has_speed{false};     // a speed was seen
    bool has_change{false};    // a change was seen
    double speed{0.0};         // w_{k-1} [rad/s]
    double before{0.0};        // w_{k-2} [rad/s]
    double change{0.0};        // d_{k-1} [rad/s]
    bool change_large{false};  // |d_{k-1}| over the threshold
    int reversals{0};          // consecutive reversals up to step k-1
    /// Takes w_k; true when it completes kChatterSteps consecutive reversals.
    bool update(double wheel_speed);
  };

  double dt_;
  long airborne_steps_{0};
  ChatterTracker chatter_l_;
  ChatterTracker chatter_r_;
};

}  // namespace wmr
