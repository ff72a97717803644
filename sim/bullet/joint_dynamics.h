#pragma once

#include <memory>
#include <vector>

#include "sim/bullet/urdf_multibody_builder.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyJointMotor;

namespace wmr {

/// The URDF's joint <dynamics> on the multibody, which has no joint damping of its own:
/// on every moving joint with q' its speed,
///   tau = -b q'                       (viscous damping)
///   |tau| <= f, opposing q', and holding q' = 0 when |load| <= f    (Coulomb friction)
///
/// Both are stable at any step for a link of any inertia (a caster wheel of 1e-6 kg m^2
/// at 1 kHz has b dt / J ~ 10 for b = 0.01, where an explicit -b q' would flip its speed
/// every step and grow):
/// - friction is a velocity constraint of the solver (btMultiBodyJointMotor with target
///   speed 0 and an impulse of at most f dt per step), solved with the contacts, so a
///   joint sticks when its load is below f and slides at f otherwise;
/// - damping is implicit Euler on the link alone, q'_next = q' / (1 + b dt / J), i.e.
///     tau = -b q' / (1 + b dt / J)
///   with J the link's own inertia about its joint axis through its centre of mass (its
///   mass for a prismatic joint). The link with what it carries has at least that inertia,
///   so the step never overshoots q' = 0; for b dt / J << 1 it is -b q'.
/// A drive wheel's damping is not applied here: its motor carries it (WheelActuation).
/// Owns its constraints and removes them from the world on destruction (the world and the
/// robot must outlive it).
class JointDynamics {
 public:
  /// Joints of `robot` with damping or friction > 0; `drive_links` are the Bullet links of
  /// the drive wheels (their friction is a constraint here too, their damping not).
  /// `dt`: the physics step [s] > 0.
  JointDynamics(const UrdfMultibody& robot, const std::vector<int>& drive_links, double dt,
                btMultiBodyDynamicsWorld& world);
  ~JointDynamics();
  JointDynamics(const JointDynamics&) = delete;
  JointDynamics& operator=(const JointDynamics&) = delete;

  /// Adds this step's damping torque (or force) to each damped passive joint of `body`.
  void apply(btMultiBody& body) const;

 private:
  struct DampedJoint {
    int link{-1};
    double damping{0.0};  // b [N m s/rad] or [N s/m]
    double inertia{0.0};  // J [kg m^2] or the link's mass [kg]
  };
  btMultiBodyDynamicsWorld* world_;
  double dt_;
  std::vector<DampedJoint> damped_;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> friction_;
};

}  // namespace wmr
