#include "controller/reference_trajectory.h"

#include <cmath>

namespace wmr {

ReferenceSample reference_from_path(const PathDerivatives& path) {
  const Eigen::Vector2d& d1 = path.velocity;
  const Eigen::Vector2d& d2 = path.acceleration;
  const double speed_squared = d1.squaredNorm();
  const double speed = std::sqrt(speed_squared);

  ReferenceSample sample;
  sample.pose = {path.position.x(), path.position.y(), std::atan2(d1.y(), d1.x())};
  sample.u_r = speed;
  sample.w_r = (d1.x() * d2.y() - d1.y() * d2.x()) / speed_squared;
  sample.u_r_dot = d1.dot(d2) / speed;
  return sample;
}

}  // namespace wmr
