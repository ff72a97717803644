#pragma once

#include "controller/differential_drive.h"
#include "controller/pose.h"

namespace wmr {

/// How a wheel-odometry increment is turned into a pose increment.
enum class OdometryIntegration {
  kEuler,     // paper eq. 7: x += ds cos(theta), y += ds sin(theta), theta += dtheta
  kExactArc,  // the exact circular arc of constant (ds, dtheta) over the increment
};

/// Dead-reckoned pose from wheel rotation increments: with ds = r (dR + dL) / 2 and
/// dtheta = r (dR - dL) / b, the exact arc is
///   x += ds / dtheta (sin(theta + dtheta) - sin theta),
///   y -= ds / dtheta (cos(theta + dtheta) - cos theta),
/// and its limit x += ds cos(theta + dtheta/2) for a straight increment.
class WheelOdometry {
 public:
  WheelOdometry(const DifferentialDrive& drive, const Pose2& initial_pose,
                OdometryIntegration integration);

  /// Adds one increment of wheel rotation [rad] since the previous update.
  void update(double delta_left, double delta_right);

  const Pose2& pose() const { return pose_; }

 private:
  DifferentialDrive drive_;
  OdometryIntegration integration_;
  Pose2 pose_;  // heading unwrapped: it accumulates [rad]
};

}  // namespace wmr
