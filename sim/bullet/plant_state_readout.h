#pragma once

#include <LinearMath/btTransform.h>

#include <array>
#include <optional>

#include "sim/bullet/ground_world.h"
#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/bullet/wheel_actuation.h"
#include "sim/plant/plant.h"

namespace wmr {

/// Reads a PlantState off the simulated robot after each step (PhysicsPlant's header
/// says what each quantity is): the axle centre's pose with an unwrapped heading,
/// velocities in the configuration the step's contacts were solved in, each side's
/// wheels, and the contact forces on the drive wheels and everything else.
class PlantStateReadout {
 public:
  /// `axle_centre` in the root link's frame [m]; `true_radius` the simulated wheels'
  /// (left, right) [m]; the heading is unwrapped from `initial_heading` [rad].
  PlantStateReadout(const btVector3& axle_centre, const std::array<double, 2>& true_radius,
                    double initial_heading);

  /// Remembers the configuration the coming step's contacts are solved in.
  void begin_step(const UrdfMultibody& robot, const btTransform& world_from_sim);

  /// Everything but the disturbance wrench (DisturbanceWrenches writes it) into `state`.
  void read(const UrdfMultibody& robot, const GroundWorld& world, const btTransform& world_from_sim,
            const WheelActuation& actuation, PlantState& state);

 private:
  btVector3 axle_centre_;
  std::array<double, 2> true_radius_;
  double previous_yaw_;  // wrapped [rad]
  // The base link and the base's centre of mass in the world as the last step began: the
  // configuration whose contact Jacobians the solver used (see read()).
  std::optional<btTransform> step_start_base_link_;
  btVector3 step_start_com_{0, 0, 0};
};

}  // namespace wmr
