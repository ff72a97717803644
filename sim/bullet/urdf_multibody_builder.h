#pragma once

#include <LinearMath/btTransform.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/robot/payload_config.h"
#include "sim/robot/robot_model.h"
#include "sim/robot/uncertainty_config.h"

class btCollisionObject;
class btCollisionShape;
class btMultiBody;
class btMultiBodyConstraint;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;

namespace wmr {

struct AnisotropicFriction;

/// How the drive wheels touch the ground.
/// Measured on the paper robot (tests/sim/physics_straight_line_test.cc and the turn in
/// physics_rolling_test.cc): heading drift over 5 m under equal torques is 8.0 deg for the
/// rigid cylinder, 0.02-0.06 deg for the soft cylinder and < 0.001 deg for the sphere; on a
/// 1 m circle the soft cylinder shows a steady 2.5 % / 1.5 % slip ratio (its contact
/// sits on a rim 0.02 m from the mid-plane, so it rolls on a path 0.02 m off the wheel's,
/// and its normal forces flicker between the rims) where the sphere shows 0.0 %. Hence
/// the sphere is the default.
enum class WheelContactModel {
  kSphere,         // a rigid sphere of the cylinder's radius: one contact point under the hub
  kSoftCylinder,   // the URDF cylinder with compliant contact (stiffness, damping below)
  kRigidCylinder,  // the URDF cylinder, rigid: contact flips between the rims (kept to
                   // measure that veer, not for use)
};

struct MultibodyBuildOptions {
  WheelContactModel wheel_contact{WheelContactModel::kSphere};
  double wheel_contact_stiffness{5e5};     // [N/m], soft cylinder only (3e5-1e6 works)
  double wheel_contact_damping{4e3};       // [N s/m], soft cylinder only (3e3-5e3 works)
  double collider_friction{1.0};           // robot side of mu = mu_robot * mu_ground [-]
  double max_coordinate_velocity{1000.0};  // joint speed clamp [rad/s] (Bullet: 100)
  double drive_wheel_armature{0.0};        // added to each drive wheel's inertia about its
                                           // axle [kg m^2] (the motor's N^2 J_rotor)
  double collision_margin{0.001};          // box and cylinder margin [m] (Bullet's 0.04 exceeds the
                                           // paper wheel's 0.02 m half-width)
  std::map<std::string, double> link_friction;  // robot-side coefficient per link, overriding
                                                // the URDF's (RobotModel::link_friction)
  UncertaintyConfig uncertainty;                // the built robot's deviation from the URDF
};

/// A drive wheel as built: its Bullet link and how its joint turns.
struct DriveWheelLink {
  int link{-1};      // Bullet link index
  bool left{true};   // the side it drives
  double sign{1.0};  // +1 when a positive joint rotation rolls it forward (axis along +y
                     // of the base), -1 when the URDF axis points the other way
};

/// A joint's URDF <dynamics>: viscous damping b and Coulomb friction f, both >= 0, for a
/// revolute joint in N m s/rad and N m, for a prismatic one in N s/m and N.
struct UrdfJointDynamics {
  double damping{0.0};
  double friction{0.0};
};

/// A URDF robot as a floating-base btMultiBody inside a world, owning its shapes,
/// colliders and joint-limit constraints (removed from the world on destruction; the
/// world must outlive this object).
///
/// Built from urdfdom, depth first in urdfdom's child order (deterministic):
/// - the root link is the base; continuous and revolute joints become revolute links
///   (revolute limits as btMultiBodyJointLimitConstraint), prismatic joints prismatic
///   links; fixed joints are merged into their parent: masses add, the COM is the mass
///   average, inertias are moved to the common COM by the parallel-axis theorem,
///   c = sum m_k c_k / M,  I = sum R_k I_k R_k^T + m_k (|p_k|^2 E - p_k p_k^T),  p_k = c_k - c,
///   colliders keep their pose in the merged frame; not a fixed caster's (caster_mount.h);
/// - each Bullet link frame is its principal inertial frame (origin at the COM, axes the
///   eigenvectors of I; a diagonal tensor keeps the URDF axes);
/// - an optional payload adds a point-like rigid mass to the base (same merge rule);
/// - options.drive_wheel_armature J_a is the motor's rotor spinning N times faster than
///   its wheel, N^2 J_r: each drive wheel gets a disc's inertia of it, J_a about its axle
///   and J_a / 2 across (a rigid body's tensor must keep the triangle inequality). Against
///   a joint armature (MuJoCo's) the gyroscopic moment is N times too large, J_a w Omega
///   (0.2 N m on the paper robot at 22 rad/s turning at 1.5 rad/s, against ~80 N m of weight
///   moment on a wheel), and the robot's yaw inertia grows by J_a (0.2 % on the paper robot);
/// - options.uncertainty scales the drive wheels' contact radius per side, the drive
///   joints' lateral distance from the axle centre, and every URDF mass and inertia;
/// - boxes, cylinders and spheres become colliders, meshes their convex hull (at most 100
///   points); drive wheels are spheres of the wheel radius under the default contact model;
/// - friction is the robot side's coefficient of each link (scenario override, else the
///   URDF's Gazebo mu1/mu2, else 0 for a fixed caster (RobotModel::fixed_casters: an ideal
///   ball caster), else collider_friction): one collider per body and coefficients; a link
///   with mu1 != mu2 gets friction max(mu1, mu2) and an AnisotropicFriction along its
///   joint's axis (mu1 along the rolling direction, mu2 along the axle);
/// - damping 0, no sleeping, self-collision off, restitution 0, no rolling friction.
/// Joint <dynamics> (damping, friction) is kept per link (joint_dynamics()) for the plant
/// to apply (JointDynamics, WheelActuation); the multibody itself has none.
class UrdfMultibody {
 public:
  /// `base_link_in_world`: pose of the root link frame. Throws InputError naming the
  /// link or joint for: a drive joint missing or not continuous/revolute, a floating or
  /// planar joint, a moving link (or the base) without mass, a
  /// non-positive-definite merged inertia.
  UrdfMultibody(const RobotModel& robot, const std::optional<PayloadConfig>& payload,
                const btTransform& base_link_in_world, const MultibodyBuildOptions& options,
                btMultiBodyDynamicsWorld& world);
  ~UrdfMultibody();
  UrdfMultibody(const UrdfMultibody&) = delete;
  UrdfMultibody& operator=(const UrdfMultibody&) = delete;

  btMultiBody& body() { return *body_; }
  const btMultiBody& body() const { return *body_; }

  /// Every drive wheel, in the order of RobotModel::all_drive_joints's joints as the tree
  /// reaches them (left and right interleave as the URDF orders them).
  const std::vector<DriveWheelLink>& drive_wheels() const { return drive_wheels_; }

  /// Pose of the base's Bullet frame (its principal inertial frame) in the root link frame.
  const btTransform& base_inertial_frame() const { return base_inertial_frame_; }
  /// Pose of the root link frame in the world.
  btTransform base_link_world_transform() const;

  /// Bullet link index of a URDF joint that became a link; nullopt for merged/unknown.
  std::optional<int> link_of_joint(const std::string& joint_name) const;
  /// Axis of a link's joint in the root link frame at zero joint positions.
  btVector3 joint_axis_in_base(int link) const;
  /// Pivot of a link's joint in the root link frame at zero joint positions [m].
  btVector3 joint_pivot_in_base(int link) const;
  /// Parent Bullet link index (-1: base).
  int parent_link(int link) const;
  /// The URDF <dynamics> of a link's joint (zeros when it has none).
  const UrdfJointDynamics& joint_dynamics(int link) const;

  /// Bullet link index (-1: base) when `object` is one of this robot's colliders.
  std::optional<int> link_of_collider(const btCollisionObject* object) const;
  /// The URDF link whose <collision> became child `child` of the collider `object` (a
  /// contact point's m_index0 or m_index1); empty when it is not one of this robot's.
  std::string urdf_link_of(const btCollisionObject* object, int child) const;

  double total_mass() const;  // [kg], payload included

  /// Recomputes the link and collider transforms after joint positions or the base pose
  /// were set directly.
  void update_transforms();
  /// Recomputes only the colliders' transforms: enough between steps, as Bullet's next
  /// step recomputes the links' cached world transforms before it reads them.
  void update_collider_transforms();
  /// Moves the colliders Bullet does not know belong to a link (a body's second friction
  /// group onwards) onto their link; call after every world step.
  void sync_extra_colliders();

 private:
  btMultiBodyDynamicsWorld* world_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<AnisotropicFriction>> anisotropic_;  // colliders' user pointers
  std::vector<std::vector<std::string>> child_links_;  // per collider (colliders_' order): the
                                                       // URDF link of each compound child
  std::vector<std::unique_ptr<btMultiBodyConstraint>> joint_limits_;
  std::vector<std::string> joint_names_;           // per Bullet link
  std::vector<btTransform> link_in_base_;          // per Bullet link: its joint frame in the root
                                                   // link frame at zero joint positions
  std::vector<btVector3> axis_in_joint_;           // per Bullet link: joint axis in its joint frame
  std::vector<UrdfJointDynamics> joint_dynamics_;  // per Bullet link
  btTransform base_inertial_frame_;
  std::vector<DriveWheelLink> drive_wheels_;
  // (extra collider, the body's primary collider whose pose it copies)
  std::vector<std::pair<btMultiBodyLinkCollider*, btMultiBodyLinkCollider*>> extra_colliders_;
};

}  // namespace wmr
