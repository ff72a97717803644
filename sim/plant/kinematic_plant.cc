#include "sim/plant/kinematic_plant.h"

#include <cmath>

namespace wmr {

KinematicPlant::KinematicPlant(const DifferentialDrive& drive, const Pose2& initial_pose,
                               const BodyVelocity& initial_velocity, double dt)
    : drive_(drive), dt_(dt) {
  state_.pose = initial_pose;
  set_wheel_speed_setpoints(drive_.wheel_speeds(initial_velocity));
}

void KinematicPlant::set_wheel_speed_setpoints(const WheelSpeeds& setpoints) {
  state_.wheel_w_l = setpoints.left;
  state_.wheel_w_r = setpoints.right;
  const BodyVelocity body = drive_.body_velocity(setpoints);
  state_.v = body.v;
  state_.w = body.w;
}

void KinematicPlant::step() {
  Pose2& p = state_.pose;
  const double theta = p.theta;
  p.x += state_.v * dt_ * std::cos(theta);
  p.y += state_.v * dt_ * std::sin(theta);
  p.theta += state_.w * dt_;
  state_.wheel_angle_l += state_.wheel_w_l * dt_;
  state_.wheel_angle_r += state_.wheel_w_r * dt_;
}

}  // namespace wmr
