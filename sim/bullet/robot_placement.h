#pragma once

#include <LinearMath/btTransform.h>

#include <array>
#include <optional>
#include <vector>

#include "controller/pose.h"
#include "sim/bullet/ground_world.h"
#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/bullet/wheel_actuation.h"

namespace wmr {

/// Puts the robot at its initial pose and velocity before t = 0 (PhysicsPlant's header,
/// "Initial state"): the axle centre on the terrain (or on an obstacle under it), settled onto its
/// contacts with the wheels held, moved back to the initial x, y and heading; swivels trailing;
/// wheels rolling with the initial velocity.
class RobotPlacement {
 public:
  /// `axle_centre` in the root link's frame [m]; `wheel_radius` nominal [m].
  RobotPlacement(UrdfMultibody& robot, GroundWorld& world, const btVector3& axle_centre,
                 double wheel_radius);

  /// Places the robot with its drive wheels touching the terrain at `pose` and lets it
  /// settle onto its contacts with `wheels` held (up to 1 s of physics, until the base is
  /// still), then moves it back to pose's x, y and heading, keeping the height, roll and
  /// pitch it settled at; every joint at rest, drive wheels at angle 0.
  void settle(const Pose2& pose, const std::vector<DrivenWheel>& wheels);

  /// Sets the base velocity to `velocity` (v at the axle centre, w), each drive wheel's
  /// speed to roll without slip on its `true_radius` (left, right), and turns each swivel
  /// of the base to trail along its pivot's velocity.
  void set_velocity(const BodyVelocity& velocity, const std::vector<DrivenWheel>& wheels,
                    const std::array<double, 2>& true_radius);

 private:
  btTransform axle_frame_on_terrain(const Pose2& pose) const;
  /// The highest point of a heightfield or an obstacle top within the robot's reach of
  /// `pose` [m]; nullopt on a plane or slope with nothing on it there (`terrain_z`: the
  /// terrain's height at pose).
  std::optional<double> highest_ground_in_reach(const Pose2& pose, double terrain_z) const;
  btTransform root_pose_for(const Pose2& axle_pose) const;

  UrdfMultibody& robot_;
  GroundWorld& world_;
  btVector3 axle_centre_;
  double wheel_radius_;
};

}  // namespace wmr
