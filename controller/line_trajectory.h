#pragma once

#include "controller/reference_trajectory.h"

namespace wmr {

/// A straight line at constant speed:  p(t) = p0 + u t (cos theta0, sin theta0).
class LineTrajectory final : public ReferenceTrajectory {
 public:
  /// start: the reference pose at t = 0; speed [m/s] > 0.
  LineTrajectory(const Pose2& start, double speed);

  PathDerivatives path_at(double t) const override;

 private:
  Eigen::Vector2d origin_;    // [m]
  Eigen::Vector2d velocity_;  // [m/s]
};

}  // namespace wmr
