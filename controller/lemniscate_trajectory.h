#pragma once

#include "controller/reference_trajectory.h"

namespace wmr {

/// Gerono's lemniscate (a figure eight), one loop per period T, with
/// phase = 2 pi t / T and half-width A, in the frame of the start pose:
///   q(t) = (A sin phase, A sin phase cos phase) = (A sin phase, A/2 sin 2 phase),
///   p(t) = p0 + Rot(theta0) q(t).
/// At t = 0 it passes through p0 heading theta0 + 45 degrees (q' = A Omega (1, 1)).
class LemniscateTrajectory final : public ReferenceTrajectory {
 public:
  /// start: the crossing point and orientation of the eight; half_width A [m] > 0;
  /// period T [s] > 0.
  LemniscateTrajectory(const Pose2& start, double half_width, double period);

  PathDerivatives path_at(double t) const override;

 private:
  Eigen::Vector2d origin_;  // [m]
  Eigen::Matrix2d rotation_;
  double half_width_;  // [m]
  double omega_;       // [rad/s], 2 pi / T
};

}  // namespace wmr
