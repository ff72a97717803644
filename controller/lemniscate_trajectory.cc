#include "controller/lemniscate_trajectory.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace wmr {

LemniscateTrajectory::LemniscateTrajectory(const Pose2& start, double half_width, double period)
    : origin_(start.x, start.y),
      rotation_(Eigen::Rotation2Dd(start.theta).toRotationMatrix()),
      half_width_(half_width),
      omega_(2.0 * std::numbers::pi / period) {}

PathDerivatives LemniscateTrajectory::path_at(double t) const {
  const double phase = omega_ * t;
  const double a = half_width_;
  const double w = omega_;
  const double s1 = std::sin(phase);
  const double c1 = std::cos(phase);
  const double s2 = std::sin(2.0 * phase);
  const double c2 = std::cos(2.0 * phase);
  const Eigen::Vector2d q(a * s1, 0.5 * a * s2);
  const Eigen::Vector2d dq(a * w * c1, a * w * c2);
  const Eigen::Vector2d ddq(-a * w * w * s1, -2.0 * a * w * w * s2);
  return {origin_ + rotation_ * q, rotation_ * dq, rotation_ * ddq};
}

}  // namespace wmr
