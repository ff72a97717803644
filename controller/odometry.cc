#include "controller/odometry.h"

#include <cmath>

namespace wmr {

WheelOdometry::WheelOdometry(const DifferentialDrive& drive, const Pose2& initial_pose,
                             OdometryIntegration integration)
    : drive_(drive), integration_(integration), pose_(initial_pose) {}

void WheelOdometry::update(double delta_left, double delta_right) {
  const BodyVelocity step = drive_.body_velocity({delta_left, delta_right});  // per increment
  const double ds = step.v;
  const double dtheta = step.w;
  const double theta = pose_.theta;
  if (integration_ == OdometryIntegration::kEuler) {
    pose_.x += ds * std::cos(theta);
    pose_.y += ds * std::sin(theta);
  } else if (std::abs(dtheta) < 1e-9) {
    // The arc formula loses precision as dtheta -> 0; the midpoint rule is its limit.
    pose_.x += ds * std::cos(theta + 0.5 * dtheta);
    pose_.y += ds * std::sin(theta + 0.5 * dtheta);
  } else {
    const double radius = ds / dtheta;
    pose_.x += radius * (std::sin(theta + dtheta) - std::sin(theta));
    pose_.y -= radius * (std::cos(theta + dtheta) - std::cos(theta));
  }
  pose_.theta = theta + dtheta;
}

}  // namespace wmr
