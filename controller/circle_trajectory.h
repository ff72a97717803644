#pragma once

#include "controller/reference_trajectory.h"

namespace wmr {

/// A circle driven at constant speed u and turn rate w (radius R = u / w, signed:
/// w > 0 turns left). With phase(t) = theta0 + w t and the centre c one radius to the
/// left of the start pose:
///   p(t) = c + R (sin phase, -cos phase),   p'(t) = u (cos phase, sin phase).
class CircleTrajectory final : public ReferenceTrajectory {
 public:
  /// start: the reference pose at t = 0; speed [m/s] > 0; angular_speed [rad/s] != 0.
  CircleTrajectory(const Pose2& start, double speed, double angular_speed);

  PathDerivatives path_at(double t) const override;

 private:
  Eigen::Vector2d centre_;  // [m]
  double radius_;           // [m], signed as angular_speed
  double start_heading_;    // [rad]
  double angular_speed_;    // [rad/s]
};

}  // namespace wmr
