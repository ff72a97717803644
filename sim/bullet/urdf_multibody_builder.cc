#include "sim/bullet/urdf_multibody_builder.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/bullet/anisotropic_friction.h"
#include "sim/bullet/caster_mount.h"
#include "sim/io/input_error.h"

namespace wmr {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// A rigid contribution to a merged body, in the body (primary link) frame.
struct MassPart {
  double mass{0.0};  // [kg]
  Vector3d com;      // [m]
  Matrix3d inertia;  // about its own COM, body axes [kg m^2]
};

struct CollisionPart {
  urdf::GeometrySharedPtr geometry;
  Isometry3d pose_in_body;
  bool drive_wheel{false};
  std::string link;                 // the URDF link it belongs to (merged bodies hold several)
  LinkFriction friction;            // robot side's coefficients [-]
  Vector3d axle{Vector3d::Zero()};  // the body's joint axis in its frame; zero: none
  Isometry3d wheel_in_body{Isometry3d::Identity()};  // drive wheel: its link frame
  double radius_scale{1.0};                          // drive wheel: true / nominal contact radius
};

// One Bullet body (the base or a link): a URDF link with its fixed descendants merged.
struct BodyPlan {
  std::string link_name;
  int parent{-1};                   // plan index of the parent body, -1 for the base
  urdf::JointConstSharedPtr joint;  // joint to the parent, null for the base
  Isometry3d joint_in_parent_body{Isometry3d::Identity()};
  std::vector<MassPart> masses;
  std::vector<CollisionPart> collisions;
  double mass{0.0};                                   // [kg]
  Isometry3d inertial_frame{Isometry3d::Identity()};  // COM + principal axes in body frame
  Vector3d principal_inertia{Vector3d::Zero()};       // [kg m^2]
  bool caster_mount{false};  // a fixed caster's body on its mount's prismatic joint
};

Isometry3d to_isometry(const urdf::Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  Isometry3d t = Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

btTransform to_bullet(const Isometry3d& t) {
  const Matrix3d& r = t.linear();
  const btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                          r(2, 2));
  return btTransform(basis,
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

[[noreturn]] void fail(const RobotModel& robot, const std::string& what) {
  std::ostringstream message;
  message << robot.source.string() << ": " << what;
  throw InputError(message.str());
}

bool is_moving_joint(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS ||
         type == urdf::Joint::PRISMATIC;
}

class Planner {
 public:
  Planner(const RobotModel& robot, const MultibodyBuildOptions& options)
      : robot_(robot), options_(options) {}

  std::vector<BodyPlan> plan() {
    const urdf::LinkConstSharedPtr root = robot_.urdf->getRoot();
    if (!root) fail(robot_, "URDF has no root link");
    plans_.push_back(BodyPlan{});
    plans_[0].link_name = root->name;
    collect(*root, 0, Isometry3d::Identity());
    return std::move(plans_);
  }

 private:
  void collect(const urdf::Link& link, int body, const Isometry3d& link_in_body) {
    const std::size_t index = static_cast<std::size_t>(body);
    if (link.inertial && link.inertial->mass > 0.0) {
      const urdf::Inertial& in = *link.inertial;
      const Isometry3d inertial_in_body = link_in_body * to_isometry(in.origin);
      Matrix3d local;
      local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Matrix3d& r = inertial_in_body.linear();
      const double scale = options_.uncertainty.mass_scale;
      plans_[index].masses.push_back(
          {scale * in.mass, inertial_in_body.translation(), scale * (r * local * r.transpose())});
    }
    const bool drive_wheel = link_is_drive_wheel(link);
    if (drive_wheel && options_.drive_wheel_armature > 0.0) {
      const urdf::Vector3& a = link.parent_joint->axis;
      const Vector3d axis = link_in_body.linear() * Vector3d(a.x, a.y, a.z).normalized();
      // A disc's inertia (a about its axis, a / 2 across it), so that the wheel's tensor
      // keeps the triangle inequality: iyy alone would make a body no rigid body can be.
      const double armature = options_.drive_wheel_armature;
      plans_[index].masses.push_back(
          {0.0, link_in_body.translation(),
           0.5 * armature * (Matrix3d::Identity() + axis * axis.transpose())});
    }
    LinkFriction friction{options_.collider_friction, options_.collider_friction};
    // A caster fixed to the chassis stands for a ball or skid caster that rolls or swivels
    // freely: frictionless unless the URDF or the scenario gives it a coefficient.
    if (is_fixed_caster(link)) friction = {0.0, 0.0};
    if (const auto urdf = robot_.link_friction.find(link.name);
        urdf != robot_.link_friction.end()) {
      friction = urdf->second;
    }
    if (const auto given = options_.link_friction.find(link.name);
        given != options_.link_friction.end()) {
      friction = {given->second, given->second};
    }
    // A moving body's frame is its joint's child link frame, where URDF gives the axis.
    const urdf::JointConstSharedPtr body_joint = plans_[index].joint;
    Vector3d axle = Vector3d::Zero();
    if (body_joint && (body_joint->type == urdf::Joint::CONTINUOUS ||
                       body_joint->type == urdf::Joint::REVOLUTE)) {
      const urdf::Vector3& a = body_joint->axis;
      axle = Vector3d(a.x, a.y, a.z).normalized();
    }
    const double radius_scale =
        drive_wheel ? options_.uncertainty.wheel_radius_scale[is_left_wheel(link) ? 0 : 1] : 1.0;
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      plans_[index].collisions.push_back(
          {collision->geometry, link_in_body * to_isometry(collision->origin), drive_wheel,
           link.name, friction, axle, link_in_body, radius_scale});
    }
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = robot_.urdf->getLink(joint->child_link_name);
      if (!child) fail(robot_, "joint " + joint->name + ": child link missing");
      const Isometry3d joint_in_body =
          link_in_body * to_isometry(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED && body == 0 && is_fixed_caster(*child) &&
          !holds_moving_joint(*child)) {
        // A fixed caster becomes a body of its own on a vertical mount (CasterMountConstraint).
        BodyPlan plan;
        plan.link_name = child->name;
        plan.parent = body;
        plan.joint = caster_mount_joint(*joint, joint_in_body);
        plan.joint_in_parent_body = joint_in_body;
        plan.caster_mount = true;
        plans_.push_back(std::move(plan));
        collect(*child, static_cast<int>(plans_.size()) - 1, Isometry3d::Identity());
      } else if (joint->type == urdf::Joint::FIXED) {
        collect(*child, body, joint_in_body);
      } else if (is_moving_joint(joint->type)) {
        BodyPlan plan;
        plan.link_name = child->name;
        plan.parent = body;
        plan.joint = joint;
        plan.joint_in_parent_body = joint_in_body;
        if (body == 0 && link_is_drive_wheel(*child)) {
          // A true track differing from the URDF's: the joint moves sideways about the
          // axle centre (body 0's frame is the root link's).
          const double centre = robot_.axle_centre.y();
          const double y = plan.joint_in_parent_body.translation().y();
          plan.joint_in_parent_body.translation().y() =
              centre + options_.uncertainty.track_width_scale * (y - centre);
        }
        plans_.push_back(std::move(plan));
        collect(*child, static_cast<int>(plans_.size()) - 1, Isometry3d::Identity());
      } else {
        fail(robot_, "joint " + joint->name +
                         ": only fixed, continuous, revolute and prismatic joints are supported");
      }
    }
  }

  bool is_fixed_caster(const urdf::Link& link) const {
    const std::vector<std::string>& casters = robot_.fixed_casters;
    return std::find(casters.begin(), casters.end(), link.name) != casters.end();
  }

  // A mount carries a caster and what is fixed to it: never a moving joint (a chassis low
  // enough to count as a caster keeps its wheels on the base).
  bool holds_moving_joint(const urdf::Link& link) const {
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      if (joint->type != urdf::Joint::FIXED) return true;
      const urdf::LinkConstSharedPtr child = robot_.urdf->getLink(joint->child_link_name);
      if (child && holds_moving_joint(*child)) return true;
    }
    return false;
  }

  // The fixed joint of a caster as the prismatic joint of its mount: along the root link's
  // z axis (the chassis's vertical; URDF gives a joint's axis in its child's frame), its
  // travel limited to kCasterMountTravel either way.
  static urdf::JointConstSharedPtr caster_mount_joint(const urdf::Joint& fixed,
                                                      const Isometry3d& joint_in_body) {
    auto mount = std::make_shared<urdf::Joint>(fixed);
    mount->type = urdf::Joint::PRISMATIC;
    const Vector3d up = joint_in_body.linear().transpose() * Vector3d::UnitZ();
    mount->axis = urdf::Vector3(up.x(), up.y(), up.z());
    mount->dynamics = nullptr;
    mount->limits = std::make_shared<urdf::JointLimits>();
    mount->limits->lower = -kCasterMountTravel;
    mount->limits->upper = kCasterMountTravel;
    return mount;
  }

  bool is_left_wheel(const urdf::Link& link) const {
    const auto& left = robot_.drive_joints.left;
    return link.parent_joint &&
           std::find(left.begin(), left.end(), link.parent_joint->name) != left.end();
  }

  bool link_is_drive_wheel(const urdf::Link& link) const {
    const urdf::JointConstSharedPtr parent = link.parent_joint;
    if (!parent) return false;
    const std::vector<std::string> joints = robot_.all_drive_joints();
    return std::find(joints.begin(), joints.end(), parent->name) != joints.end();
  }

  const RobotModel& robot_;
  const MultibodyBuildOptions& options_;
  std::vector<BodyPlan> plans_;
};

// Mass, COM and principal inertial frame of a merged body.
void combine_mass(const RobotModel& robot, BodyPlan& plan) {
  double mass = 0.0;
  Vector3d weighted = Vector3d::Zero();
  for (const MassPart& part : plan.masses) {
    mass += part.mass;
    weighted += part.mass * part.com;
  }
  if (!(mass > 0.0)) {
    fail(robot, "link " + plan.link_name +
                    ": a moving link (or the base) needs mass > 0 (got 0 after merging fixed "
                    "children)");
  }
  const Vector3d com = weighted / mass;
  Matrix3d inertia = Matrix3d::Zero();
  for (const MassPart& part : plan.masses) {
    const Vector3d p = part.com - com;
    inertia +=
        part.inertia + part.mass * (p.squaredNorm() * Matrix3d::Identity() - p * p.transpose());
  }
  Matrix3d axes = Matrix3d::Identity();
  Vector3d principal = inertia.diagonal();
  const double off_diagonal =
      std::abs(inertia(0, 1)) + std::abs(inertia(0, 2)) + std::abs(inertia(1, 2));
  if (off_diagonal > 1e-12 * inertia.trace()) {
    const Eigen::SelfAdjointEigenSolver<Matrix3d> solver(inertia);
    axes = solver.eigenvectors();
    principal = solver.eigenvalues();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  }
  if (!(principal.minCoeff() > 0.0)) {
    std::ostringstream what;
    what << "link " << plan.link_name << ": inertia is not positive definite (principal moments "
         << principal.transpose() << ")";
    fail(robot, what.str());
  }
  plan.mass = mass;
  plan.principal_inertia = principal;
  plan.inertial_frame = Isometry3d::Identity();
  plan.inertial_frame.linear() = axes;
  plan.inertial_frame.translation() = com;
}

btVector3 to_bullet(const Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

/// A mesh collider as PyBullet makes one: the convex hull of its points, simplified to
/// at most kMaxHullPoints by btShapeHull when it has more.
constexpr int kMaxHullPoints = 100;

std::unique_ptr<btCollisionShape> make_hull(const RobotModel& robot, const CollisionPart& part,
                                            const urdf::Mesh& mesh, double margin) {
  const Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  btConvexHullShape full;
  for (const Vector3d& p : robot.mesh(part.link, mesh.filename, true).points->points) {
    full.addPoint(to_bullet(Vector3d(scale.cwiseProduct(p))), false);
  }
  full.recalcLocalAabb();
  full.setMargin(0.0);
  if (full.getNumPoints() <= kMaxHullPoints) {
    auto hull = std::make_unique<btConvexHullShape>(&full.getUnscaledPoints()[0].getX(),
                                                    full.getNumPoints(), sizeof(btVector3));
    hull->optimizeConvexHull();
    hull->setMargin(margin);
    hull->recalcLocalAabb();  // the cached box was made with Bullet's default margin
    return hull;
  }
  btShapeHull simplified(&full);
  simplified.buildHull(0.0);
  auto hull = std::make_unique<btConvexHullShape>(&simplified.getVertexPointer()->getX(),
                                                  simplified.numVertices(), sizeof(btVector3));
  hull->setMargin(margin);
  hull->recalcLocalAabb();
  return hull;
}

/// The collider of one URDF <collision>. A drive wheel is a sphere of the wheel radius on
/// its axle under the default contact model (`pose` moves to the wheel's link frame when
/// its geometry was a mesh).
std::unique_ptr<btCollisionShape> make_shape(const RobotModel& robot, const CollisionPart& part,
                                             const MultibodyBuildOptions& options, Isometry3d* pose,
                                             bool* soft) {
  const urdf::Geometry& geometry = *part.geometry;
  const bool wheel_sphere = part.drive_wheel && options.wheel_contact == WheelContactModel::kSphere;
  if (geometry.type == urdf::Geometry::BOX) {
    const urdf::Vector3& d = dynamic_cast<const urdf::Box&>(geometry).dim;
    auto shape = std::make_unique<btBoxShape>(btVector3(d.x / 2, d.y / 2, d.z / 2));
    shape->setMargin(options.collision_margin);
    return shape;
  }
  if (geometry.type == urdf::Geometry::CYLINDER) {
    const auto& cylinder = dynamic_cast<const urdf::Cylinder&>(geometry);
    const double radius = part.radius_scale * cylinder.radius;
    if (wheel_sphere) return std::make_unique<btSphereShape>(radius);
    auto shape = std::make_unique<btCylinderShapeZ>(btVector3(radius, radius, cylinder.length / 2));
    shape->setMargin(options.collision_margin);
    *soft =
        *soft || (part.drive_wheel && options.wheel_contact == WheelContactModel::kSoftCylinder);
    return shape;
  }
  if (geometry.type == urdf::Geometry::SPHERE) {
    return std::make_unique<btSphereShape>(part.radius_scale *
                                           dynamic_cast<const urdf::Sphere&>(geometry).radius);
  }
  if (geometry.type == urdf::Geometry::MESH) {
    if (wheel_sphere) {
      *pose = part.wheel_in_body;
      return std::make_unique<btSphereShape>(part.radius_scale * robot.wheel_radius);
    }
    return make_hull(robot, part, dynamic_cast<const urdf::Mesh&>(geometry),
                     options.collision_margin);
  }
  fail(robot, "link " + part.link + ": unknown collision geometry");
}

}  // namespace

UrdfMultibody::UrdfMultibody(const RobotModel& robot, const std::optional<PayloadConfig>& payload,
                             const btTransform& base_link_in_world,
                             const MultibodyBuildOptions& options, btMultiBodyDynamicsWorld& world)
    : world_(&world) {
  if (!robot.urdf) fail(robot, "robot model holds no parsed URDF");
  for (const std::string& name : robot.all_drive_joints()) {
    const urdf::JointConstSharedPtr joint = robot.urdf->getJoint(name);
    if (!joint) fail(robot, "drive joint " + name + " not found");
    if (joint->type != urdf::Joint::CONTINUOUS && joint->type != urdf::Joint::REVOLUTE) {
      fail(robot, "drive joint " + name + ": must be continuous or revolute");
    }
  }

  std::vector<BodyPlan> plans = Planner(robot, options).plan();
  if (payload && payload->mass > 0.0) {
    const Vector3d inertia(payload->inertia[0], payload->inertia[1], payload->inertia[2]);
    plans[0].masses.push_back(
        {payload->mass, Vector3d(payload->position[0], payload->position[1], payload->position[2]),
         inertia.asDiagonal()});
  }
  for (BodyPlan& plan : plans) combine_mass(robot, plan);

  const int link_count = static_cast<int>(plans.size()) - 1;
  body_ = std::make_unique<btMultiBody>(link_count, plans[0].mass,
                                        to_bullet(plans[0].principal_inertia),
                                        /*fixedBase=*/false, /*canSleep=*/false);
  base_inertial_frame_ = to_bullet(plans[0].inertial_frame);
  body_->setBaseWorldTransform(base_link_in_world * base_inertial_frame_);

  joint_names_.resize(static_cast<std::size_t>(link_count));
  link_in_base_.resize(static_cast<std::size_t>(link_count));
  axis_in_joint_.resize(static_cast<std::size_t>(link_count));
  joint_dynamics_.resize(static_cast<std::size_t>(link_count));
  for (int i = 1; i <= link_count; ++i) {
    const BodyPlan& plan = plans[static_cast<std::size_t>(i)];
    const BodyPlan& parent = plans[static_cast<std::size_t>(plan.parent)];
    const int link = i - 1;
    const std::size_t slot = static_cast<std::size_t>(link);
    // The construction of Bullet's own URDF importer (URDF2Bullet): link frames are
    // principal inertial frames, the joint frame sits between them.
    const btTransform parent_to_joint = to_bullet(plan.joint_in_parent_body);
    const btTransform offset_in_parent =
        to_bullet(parent.inertial_frame).inverse() * parent_to_joint;
    const btTransform offset_in_this = to_bullet(plan.inertial_frame).inverse();
    const btQuaternion rot_parent_to_this =
        offset_in_this.getRotation() * offset_in_parent.inverse().getRotation();
    const urdf::Vector3& a = plan.joint->axis;
    const btVector3 axis = btVector3(a.x, a.y, a.z).normalized();
    const btVector3 axis_in_this = quatRotate(offset_in_this.getRotation(), axis);
    const int parent_link = plan.parent - 1;
    const btVector3 inertia = to_bullet(plan.principal_inertia);
    if (plan.joint->type == urdf::Joint::PRISMATIC) {
      body_->setupPrismatic(link, plan.mass, inertia, parent_link, rot_parent_to_this, axis_in_this,
                            offset_in_parent.getOrigin(), -offset_in_this.getOrigin(), true);
    } else {
      body_->setupRevolute(link, plan.mass, inertia, parent_link, rot_parent_to_this, axis_in_this,
                           offset_in_parent.getOrigin(), -offset_in_this.getOrigin(), true);
    }
    joint_names_[slot] = plan.joint->name;
    if (plan.joint->dynamics) {
      joint_dynamics_[slot] = {plan.joint->dynamics->damping, plan.joint->dynamics->friction};
    }
    axis_in_joint_[slot] = axis;
    link_in_base_[slot] = (parent_link < 0 ? btTransform::getIdentity()
                                           : link_in_base_[static_cast<std::size_t>(parent_link)]) *
                          parent_to_joint;
    const auto& left = robot.drive_joints.left;
    const auto& right = robot.drive_joints.right;
    if (std::find(left.begin(), left.end(), plan.joint->name) != left.end()) {
      drive_wheels_.push_back({link, true, 1.0});
    }
    if (std::find(right.begin(), right.end(), plan.joint->name) != right.end()) {
      drive_wheels_.push_back({link, false, 1.0});
    }
  }
  body_->finalizeMultiDof();
  body_->setCanSleep(false);
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setMaxCoordinateVelocity(options.max_coordinate_velocity);
  body_->setHasSelfCollision(false);
  body_->setUseGyroTerm(true);

  for (DriveWheelLink& wheel : drive_wheels_) {
    wheel.sign = joint_axis_in_base(wheel.link).y() >= 0.0 ? 1.0 : -1.0;
  }

  // Colliders: one compound per body and robot-side friction (Bullet keeps friction per
  // collision object), children placed relative to the body's inertial frame.
  for (int i = 0; i <= link_count; ++i) {
    const BodyPlan& plan = plans[static_cast<std::size_t>(i)];
    std::vector<LinkFriction> frictions;  // in first-use order: deterministic
    for (const CollisionPart& part : plan.collisions) {
      if (std::find(frictions.begin(), frictions.end(), part.friction) == frictions.end()) {
        frictions.push_back(part.friction);
      }
    }
    for (std::size_t group = 0; group < frictions.size(); ++group) {
      auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
      bool soft = false;
      std::vector<std::string> child_links;
      for (const CollisionPart& part : plan.collisions) {
        if (part.friction != frictions[group]) continue;
        child_links.push_back(part.link);
        Isometry3d pose = part.pose_in_body;
        std::unique_ptr<btCollisionShape> shape = make_shape(robot, part, options, &pose, &soft);
        compound->addChildShape(to_bullet(plan.inertial_frame.inverse() * pose), shape.get());
        shapes_.push_back(std::move(shape));
      }
      auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), i - 1);
      collider->setCollisionShape(compound.get());
      const LinkFriction& friction = frictions[group];
      // mu1 along the rolling direction, mu2 along the axle, the body's joint axis in the
      // collider's (inertial) frame; a body no axle turns takes the smaller both ways
      // (RobotModel already gives such links one coefficient).
      Vector3d axle = Vector3d::Zero();
      for (const CollisionPart& part : plan.collisions) {
        if (part.friction == friction) axle = plan.inertial_frame.linear().transpose() * part.axle;
      }
      const bool anisotropic = friction.mu1 != friction.mu2 && axle.norm() > 0.5;
      const double mu =
          anisotropic ? std::max(friction.mu1, friction.mu2) : std::min(friction.mu1, friction.mu2);
      collider->setFriction(mu);
      if (anisotropic) {
        anisotropic_.push_back(std::make_unique<AnisotropicFriction>(
            AnisotropicFriction{to_bullet(axle), friction.mu1 / mu, friction.mu2 / mu}));
        collider->setUserPointer(anisotropic_.back().get());
      }
      collider->setRestitution(0.0);
      collider->setRollingFriction(0.0);
      collider->setSpinningFriction(0.0);
      collider->setActivationState(DISABLE_DEACTIVATION);
      if (soft) {
        collider->setContactStiffnessAndDamping(options.wheel_contact_stiffness,
                                                options.wheel_contact_damping);
      }
      if (group > 0) {
        extra_colliders_.push_back({collider.get(), colliders_.back().get()});
      } else if (i == 0) {
        body_->setBaseCollider(collider.get());
      } else {
        body_->getLink(i - 1).m_collider = collider.get();
      }
      shapes_.push_back(std::move(compound));
      colliders_.push_back(std::move(collider));
      child_links_.push_back(std::move(child_links));
    }
  }
  update_transforms();
  world.addMultiBody(body_.get());
  for (const auto& collider : colliders_) {
    world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                             btBroadphaseProxy::AllFilter);
  }
  for (int link = 0; link < link_count; ++link) {
    const BodyPlan& plan = plans[static_cast<std::size_t>(link + 1)];
    if (plan.joint->type == urdf::Joint::CONTINUOUS || !plan.joint->limits) continue;
    const double lower = plan.joint->limits->lower;
    const double upper = plan.joint->limits->upper;
    if (!(lower < upper)) continue;  // urdfdom's 0..0 default: no limit was given
    auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(body_.get(), link, lower, upper);
    world.addMultiBodyConstraint(limit.get());
    joint_limits_.push_back(std::move(limit));
  }
  // Each caster's mount is sprung for the weight shared evenly by every drive wheel and
  // fixed caster (the robot's mass, payload included).
  double mass = 0.0;
  int casters = 0;
  for (const BodyPlan& plan : plans) {
    mass += plan.mass;
    casters += plan.caster_mount ? 1 : 0;
  }
  const double gravity = world.getGravity().length();
  const int supports = static_cast<int>(drive_wheels_.size()) + casters;
  for (int link = 0; link < link_count && gravity > 0.0; ++link) {
    if (!plans[static_cast<std::size_t>(link + 1)].caster_mount) continue;
    auto mount = std::make_unique<CasterMountConstraint>(
        body_.get(), link, caster_mount_spring(mass * gravity / supports, gravity));
    world.addMultiBodyConstraint(mount.get());
    joint_limits_.push_back(std::move(mount));
  }
}

UrdfMultibody::~UrdfMultibody() {
  for (const auto& limit : joint_limits_) world_->removeMultiBodyConstraint(limit.get());
  for (const auto& collider : colliders_) world_->removeCollisionObject(collider.get());
  if (body_) world_->removeMultiBody(body_.get());
}

btTransform UrdfMultibody::base_link_world_transform() const {
  return body_->getBaseWorldTransform() * base_inertial_frame_.inverse();
}

std::optional<int> UrdfMultibody::link_of_joint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joint_names_.size(); ++i) {
    if (joint_names_[i] == joint_name) return static_cast<int>(i);
  }
  return std::nullopt;
}

btVector3 UrdfMultibody::joint_axis_in_base(int link) const {
  const std::size_t slot = static_cast<std::size_t>(link);
  return link_in_base_[slot].getBasis() * axis_in_joint_[slot];
}

btVector3 UrdfMultibody::joint_pivot_in_base(int link) const {
  return link_in_base_[static_cast<std::size_t>(link)].getOrigin();
}

int UrdfMultibody::parent_link(int link) const { return body_->getParent(link); }

const UrdfJointDynamics& UrdfMultibody::joint_dynamics(int link) const {
  return joint_dynamics_[static_cast<std::size_t>(link)];
}

std::optional<int> UrdfMultibody::link_of_collider(const btCollisionObject* object) const {
  const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(object);
  if (collider == nullptr || collider->m_multiBody != body_.get()) return std::nullopt;
  return collider->m_link;
}

std::string UrdfMultibody::urdf_link_of(const btCollisionObject* object, int child) const {
  for (std::size_t i = 0; i < colliders_.size(); ++i) {
    if (colliders_[i].get() != object) continue;
    const std::vector<std::string>& links = child_links_[i];
    if (child >= 0 && static_cast<std::size_t>(child) < links.size()) {
      return links[static_cast<std::size_t>(child)];
    }
    return links.empty() ? std::string() : links.front();
  }
  return {};
}

double UrdfMultibody::total_mass() const {
  double mass = body_->getBaseMass();
  for (int i = 0; i < body_->getNumLinks(); ++i) mass += body_->getLinkMass(i);
  return mass;
}

void UrdfMultibody::update_transforms() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body_->forwardKinematics(world_to_local, local_origin);
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  sync_extra_colliders();
}

void UrdfMultibody::update_collider_transforms() {
  // Bullet computes the colliders' poses from the base pose and the joints' cached
  // rotations, not from forwardKinematics' results.
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  sync_extra_colliders();
}

void UrdfMultibody::sync_extra_colliders() {
  for (const auto& [extra, primary] : extra_colliders_) {
    extra->setWorldTransform(primary->getWorldTransform());
    extra->setInterpolationWorldTransform(primary->getWorldTransform());
  }
}

}  // namespace wmr
