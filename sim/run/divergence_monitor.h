#pragma once

#include <optional>
#include <string>

#include "sim/plant/plant.h"

namespace wmr {

/// Decides when a simulation has left the physically meaningful regime: a NaN or inf
/// in the state, a tilt over 45 degrees (the robot is flipping), or both drive wheels
/// off the ground for 0.5 s.
class DivergenceMonitor {
 public:
  /// dt: the physics step [s] > 0.
  explicit DivergenceMonitor(double dt);

  /// The reason the state after `step` diverged, or nothing while it is sound.
  std::optional<std::string> check(const PlantState& state, long step);

  static constexpr double kMaxTilt = 0.7853981633974483;  // 45 degrees [rad]
  static constexpr double kMaxAirborneTime = 0.5;         // [s]

 private:
  double dt_;
  long airborne_steps_{0};
};

}  // namespace wmr
