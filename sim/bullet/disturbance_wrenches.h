#pragma once

#include <LinearMath/btTransform.h>

#include <array>
#include <cstdint>
#include <vector>

#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/robot/robot_model.h"
#include "sim/run/disturbance_config.h"
#include "sim/run/disturbance_schedule.h"

namespace wmr {

/// The disturbances of a run applied to the robot's bodies: before each step every active
/// one adds its force or torque, mapped from its frame (the world's, or the body's axes)
/// into the simulation's, at the centre of mass of the body that holds its link (the base
/// by default; a link joined by fixed joints belongs to its parent's body).
class DisturbanceWrenches {
 public:
  /// The schedule of `disturbances` (DisturbanceSchedule; throws what it throws).
  DisturbanceWrenches(const std::vector<DisturbanceConfig>& disturbances, double dt,
                      std::uint64_t seed);

  /// Finds each disturbance's body in `built`. Throws InputError for a link the robot
  /// does not have.
  void attach(const RobotModel& robot, const UrdfMultibody& built);

  /// Adds the wrenches of physics step `step` to `built`'s bodies and writes their sums,
  /// in the world frame, to *force and *torque. Does nothing (and leaves both) in a run
  /// without disturbances.
  void apply(long step, const btTransform& world_from_sim, UrdfMultibody& built,
             std::array<double, 3>* force, std::array<double, 3>* torque);

 private:
  DisturbanceSchedule schedule_;
  std::vector<int> bodies_;  // per disturbance: its Bullet body (-1: the base)
};

}  // namespace wmr
