#include "controller/circle_trajectory.h"

#include <cmath>

namespace wmr {

CircleTrajectory::CircleTrajectory(const Pose2& start, double speed, double angular_speed)
    : centre_(start.x - speed / angular_speed * std::sin(start.theta),
              start.y + speed / angular_speed * std::cos(start.theta)),
      radius_(speed / angular_speed),
      start_heading_(start.theta),
      angular_speed_(angular_speed) {}

PathDerivatives CircleTrajectory::path_at(double t) const {
  const double phase = start_heading_ + angular_speed_ * t;
  const double s = std::sin(phase);
  const double c = std::cos(phase);
  const double w = angular_speed_;
  return {centre_ + radius_ * Eigen::Vector2d(s, -c), radius_ * w * Eigen::Vector2d(c, s),
          radius_ * w * w * Eigen::Vector2d(-s, c)};
}

}  // namespace wmr
