#pragma once

#include <cstddef>
#include <vector>

#include "controller/cubic_spline.h"
#include "controller/reference_trajectory.h"

namespace wmr {

/// A path through timed samples (t_i, x_i, y_i), i = 0..n: x(t) and y(t) are each the
/// not-a-knot cubic spline through their samples (controller/cubic_spline.h), so the
/// path is C² and the reference's speed, heading, turn rate and acceleration
/// (eq. 8-10, reference_from_path) come from the splines' first two derivatives.
/// For samples of a smooth path at spacing h they are off by O(h^4) in position,
/// O(h^3) in velocity and O(h^2) in acceleration; a path whose coordinates are cubics
/// in t is reproduced exactly.
///
/// Not-a-knot rather than natural ends: recorded motion rarely has zero acceleration
/// at its ends (a circle's is centripetal), and natural ends would force it there,
/// bending the first and last samples' interval off the path by O(h^2) and setting
/// w_r to 0 at t = 0.
///
/// The reference starts at the first sample: at simulated time t it is the path at
/// t_0 + t, for t in [0, end_time()]; past either end the end pieces' cubics continue.
class SampledTrajectory final : public ReferenceTrajectory {
 public:
  /// The slowest point of the path found by slowest().
  struct Slowest {
    double speed{0.0};      // |p'| [m/s]
    double time{0.0};       // simulated time [s], in [0, end_time()]
    std::size_t sample{0};  // the sample at the start of its interval
  };

  /// times [s] strictly increasing, x, y [m]. Throws std::invalid_argument when the
  /// sizes differ, there are fewer than 4 samples, or a time does not increase
  /// (CubicSpline's message).
  SampledTrajectory(std::vector<double> times, std::vector<double> x, std::vector<double> y);

  PathDerivatives path_at(double t) const override;

  /// t_n - t_0 [s]: the simulated time of the last sample.
  double end_time() const;
  /// The lowest speed |p'| over [0, end_time()], among `per_interval` evenly spaced
  /// points of each sample interval and the last sample. Between two of them the
  /// speed changes by at most max|p''| h / per_interval, which bounds what it can miss.
  /// REQUIRES: per_interval >= 1.
  Slowest slowest(int per_interval) const;

 private:
  double start_time_;  // t_0 [s]
  CubicSpline x_;
  CubicSpline y_;
};

}  // namespace wmr
