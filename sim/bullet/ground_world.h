#pragma once

#include <LinearMath/btTransform.h>

#include <memory>

#include "sim/world/physics_config.h"

class btCollisionObject;
class btMultiBodyDynamicsWorld;

namespace wmr {

/// Coulomb coefficient of the ground at (x, y) [m]: the last friction patch that
/// contains the point (bounds included), else physics.ground_friction.
double ground_friction_at(const PhysicsConfig& physics, double x, double y);

/// A Bullet multibody world with gravity -9.81 m/s^2 along z and a static ground plane
/// z = 0 whose friction varies over the plane (PhysicsConfig::friction_patches).
///
/// Friction patches are applied per contact point, not as geometry: after collision
/// detection and before the solver runs, every ground contact point gets
///   mu = mu_other_body * ground_friction_at(x, y)   (x, y: the point on the ground),
/// so Bullet's "product of the two coefficients" rule holds everywhere and a wheel
/// crossing a patch edge meets no step or seam (thin boxes on the plane would add a
/// second, overlapping contact and an edge to climb).
///
/// Friction is isotropic Coulomb (CoulombFrictionSolver): at every contact the friction
/// impulse lies in the disk |lambda| <= mu N and, while the contact slides, opposes its
/// end-of-step slip velocity, at any heading and for any mix of rolling and lateral slip.
/// A robot collider with Gazebo's mu1 != mu2 (AnisotropicFriction) gets the ellipse
/// |(lambda_1 / mu1, lambda_2 / mu2)| <= N instead, its axes along its wheel's rolling
/// direction and axle; the ground's coefficient scales both.
///
/// The robot's contacts with the ground are found without Bullet's broadphase, a plane's
/// and a sphere's on a heightfield in closed form (RobotGroundCollision), unless
/// physics.collision asks for Bullet's generic pipeline; both give the same points.
///
/// The contact solver iterates to convergence (residual 1e-10, at most 50 sweeps).
///
/// Determinism: the world, solver and ground are created fresh per instance, solver
/// order randomisation stays off and overlapping pairs are sorted, so the same inputs
/// give bit-identical results. Not thread-safe; one world per thread.
class GroundWorld {
 public:
  /// Throws std::invalid_argument when dt <= 0, a friction is negative or a patch is
  /// empty (x_min > x_max or y_min > y_max).
  explicit GroundWorld(const PhysicsConfig& physics);
  ~GroundWorld();
  GroundWorld(const GroundWorld&) = delete;
  GroundWorld& operator=(const GroundWorld&) = delete;

  btMultiBodyDynamicsWorld& world();
  const btMultiBodyDynamicsWorld& world() const;
  const btCollisionObject& ground() const;
  const PhysicsConfig& physics() const { return physics_; }

  /// Where the simulation's frame lies in the world (default identity), for a plant that
  /// simulates in a frame turned about z: friction patches are looked up at the world
  /// point of each contact.
  void set_world_from_sim(const btTransform& world_from_sim);

  /// One physics step of physics.dt: stepSimulation(dt, 0, dt), i.e. exactly one
  /// internal step, after which Bullet clears the applied forces and joint torques.
  void step();

 private:
  struct Bullet;
  PhysicsConfig physics_;
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace wmr
