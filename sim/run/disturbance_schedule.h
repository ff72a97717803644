#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/run/disturbance_config.h"

namespace wmr {

/// The values of a run's disturbances over time, in each disturbance's own frame (the
/// plant maps them to the world and applies them).
///
/// A force or torque is its constant value while start <= t < start + duration, else 0.
/// A random force is, on each axis, an Ornstein-Uhlenbeck process x with stationary
/// standard deviation s and correlation time T, advanced exactly per step:
///   x_{k+1} = x_k e^(-dt/T) + s sqrt(1 - e^(-2 dt/T)) n_k,   n_k ~ N(0, 1),
/// started from its stationary distribution at `start`, so that its autocorrelation is
/// s^2 e^(-|tau|/T) for any dt. The normals are sim/run/portable_random.h's (mt19937_64
/// through Box-Muller, not std::normal_distribution, whose output differs between
/// standard libraries): a seed gives the same gusts everywhere.
class DisturbanceSchedule {
 public:
  /// REQUIRES: validated configs (start >= 0, duration > 0, correlation_time > 0,
  /// stddev >= 0).
  DisturbanceSchedule(std::vector<DisturbanceConfig> disturbances, double dt, std::uint64_t seed);

  /// Sets every value for the step that starts at step * dt.
  void update(long step);

  const std::vector<DisturbanceConfig>& disturbances() const { return disturbances_; }
  /// Disturbance i's value in its frame for the current step [N or N m].
  const std::array<double, 3>& value(std::size_t i) const { return values_[i]; }

 private:
  std::vector<DisturbanceConfig> disturbances_;
  double dt_;
  std::mt19937_64 random_;
  std::vector<std::array<double, 3>> values_;
  std::vector<std::array<double, 3>> gusts_;  // the random forces' processes, once started
  std::vector<bool> started_;
};

}  // namespace wmr
