#include "controller/line_trajectory.h"

#include <cmath>

namespace wmr {

LineTrajectory::LineTrajectory(const Pose2& start, double speed)
    : origin_(start.x, start.y),
      velocity_(speed * std::cos(start.theta), speed * std::sin(start.theta)) {}

PathDerivatives LineTrajectory::path_at(double t) const {
  return {origin_ + t * velocity_, velocity_, Eigen::Vector2d::Zero()};
}

}  // namespace wmr
