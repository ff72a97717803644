#pragma once

#include <LinearMath/btTransform.h>

#include "sim/bullet/ground_world.h"
#include "sim/bullet/urdf_multibody_builder.h"

namespace wmr {

/// The frame the simulation runs in, which turns with the robot. Bullet's multibody
/// solver fixes the two friction rows of a ground contact to the world's x and y. Friction
/// does not depend on them beyond round-off (CoulombFrictionSolver: a disk, or an ellipse
/// whose axes follow the wheel's axle); the simulation still runs in a frame that keeps the robot
/// heading along x, so that it does not depend on the heading even to the bit (the rows' directions
/// and the solver's order would otherwise round differently at every heading). The physics of a
/// level, uniform ground is the same in any frame turned about z.
class HeadingFrame {
 public:
  /// Turns the whole robot back about the vertical through its root link by its heading
  /// there, and adds the turn to world_from_sim() (the world's friction patches follow it).
  void realign(UrdfMultibody& robot, GroundWorld& world);

  /// The world pose of the simulation's frame: every reported quantity is mapped through it.
  const btTransform& world_from_sim() const { return world_from_sim_; }

 private:
  btTransform world_from_sim_{btTransform::getIdentity()};
};

}  // namespace wmr
