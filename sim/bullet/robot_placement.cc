#include "sim/bullet/robot_placement.h"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/world/terrain_surface.h"

namespace wmr {
namespace {

// Settling before t = 0 (wheels held, no torque): done when the base moves slower than
// these for kSettleQuietSteps steps in a row, or after kMaxSettleTime.
constexpr double kSettleSpeed = 1e-4;   // [m/s]
constexpr double kSettleRate = 1e-3;    // [rad/s]
constexpr long kSettleQuietSteps = 20;  // [-]
constexpr double kMaxSettleTime = 1.0;  // [s]
// On a heightfield or an obstacle the robot starts this far above the highest point under
// it [m], then settles onto it.
constexpr double kHeightfieldClearance = 2e-3;

// Every hit of a vertical ray on an obstacle (not the terrain, not the robot), keeping
// the highest.
struct ObstacleTopCallback : btCollisionWorld::RayResultCallback {
  ObstacleTopCallback(const UrdfMultibody& robot, const btCollisionObject& ground,
                      const btVector3& from, const btVector3& to)
      : robot_(robot), ground_(ground), from_(from), to_(to) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    return object != &ground_ && !robot_.link_of_collider(object).has_value();
  }
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& result, bool) override {
    const double z = from_.z() + (to_.z() - from_.z()) * result.m_hitFraction;
    highest = highest ? std::max(*highest, z) : z;
    return 1.0;  // every hit along the ray, not only the nearest
  }
  std::optional<double> highest;

 private:
  const UrdfMultibody& robot_;
  const btCollisionObject& ground_;
  btVector3 from_, to_;
};

}  // namespace

RobotPlacement::RobotPlacement(UrdfMultibody& robot, GroundWorld& world,
                               const btVector3& axle_centre, double wheel_radius)
    : robot_(robot), world_(world), axle_centre_(axle_centre), wheel_radius_(wheel_radius) {}

btTransform RobotPlacement::axle_frame_on_terrain(const Pose2& pose) const {
  const TerrainConfig& terrain = world_.physics().terrain;
  if (terrain.type == TerrainConfig::Type::kFlat) {
    const std::optional<double> highest = highest_ground_in_reach(pose, 0.0);
    return btTransform(btQuaternion(btVector3(0, 0, 1), pose.theta),
                       btVector3(pose.x, pose.y, highest ? *highest + kHeightfieldClearance : 0.0));
  }
  // z along the normal n; x the tangent whose projection on the ground points along theta:
  // (cos th, sin th, s) with n . x = 0.
  const std::array<double, 3> n = terrain_normal(terrain, pose.x, pose.y);
  const btVector3 up(n[0], n[1], n[2]);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const btVector3 forward = btVector3(c, s, -(n[0] * c + n[1] * s) / n[2]).normalized();
  const btVector3 left = up.cross(forward);
  const btMatrix3x3 basis(forward.x(), left.x(), up.x(), forward.y(), left.y(), up.y(), forward.z(),
                          left.z(), up.z());
  const double z = terrain_height(terrain, pose.x, pose.y);
  const std::optional<double> highest = highest_ground_in_reach(pose, z);
  if (!highest) return btTransform(basis, btVector3(pose.x, pose.y, z));
  return btTransform(
      basis, btVector3(pose.x, pose.y, z) + up * ((*highest - z) / up.z() + kHeightfieldClearance));
}

std::optional<double> RobotPlacement::highest_ground_in_reach(const Pose2& pose,
                                                              double terrain_z) const {
  const TerrainConfig& terrain = world_.physics().terrain;
  const bool heightfield = terrain.type == TerrainConfig::Type::kHeightfield;
  if (!heightfield && world_.physics().obstacles.empty()) return std::nullopt;
  // The robot's reach: its farthest joint pivot from the axle centre plus a wheel radius,
  // sampled on a 17 x 17 grid.
  double reach = 0.0;
  for (int link = 0; link < robot_.body().getNumLinks(); ++link) {
    const btVector3 d = robot_.joint_pivot_in_base(link) - axle_centre_;
    reach = std::max(reach, std::hypot(d.x(), d.y()));
  }
  reach += wheel_radius_;
  double highest = terrain_z;
  bool raised = heightfield;  // a heightfield always clears its highest point
  for (int i = -8; i <= 8; ++i) {
    for (int j = -8; j <= 8; ++j) {
      const double x = pose.x + reach * i / 8.0, y = pose.y + reach * j / 8.0;
      const double ground = terrain_height(terrain, x, y);
      if (heightfield) highest = std::max(highest, ground);
      if (world_.physics().obstacles.empty()) continue;
      // An obstacle's top under the robot (above the terrain there): the robot starts on it.
      const btVector3 from(x, y, ground + 2.0 * kMaxGroundExtent), to(x, y, ground);
      ObstacleTopCallback hits(robot_, world_.ground(), from, to);
      world_.world().rayTest(from, to, hits);
      if (hits.highest && *hits.highest > ground) {
        highest = std::max(highest, *hits.highest);
        raised = true;
      }
    }
  }
  return raised ? std::optional<double>(highest) : std::nullopt;
}

btTransform RobotPlacement::root_pose_for(const Pose2& axle_pose) const {
  // world <- axle frame (on the ground, heading theta) <- root link (axle centre at -c).
  return axle_frame_on_terrain(axle_pose) * btTransform(btQuaternion::getIdentity(), -axle_centre_);
}

void RobotPlacement::settle(const Pose2& pose, const std::vector<DrivenWheel>& wheels) {
  // Placed with the drive wheels touching the terrain, the robot rests on its contacts
  // (a light chassis rocks onto its caster, soft contacts sink) with the wheels held,
  // and is then moved back to the initial pose in x, y and heading, keeping the height,
  // roll and pitch it settled at.
  btMultiBody& body = robot_.body();
  body.setBaseWorldTransform(root_pose_for(pose) * robot_.base_inertial_frame());
  robot_.update_transforms();
  const double dt = world_.physics().dt;
  const long max_steps = std::max(1L, std::lround(kMaxSettleTime / dt));
  long quiet = 0;
  for (long step = 0; step < max_steps && quiet < kSettleQuietSteps; ++step) {
    for (const DrivenWheel& wheel : wheels) body.setJointVel(wheel.link.link, 0.0);
    world_.step();
    robot_.sync_extra_colliders();
    const bool still =
        body.getBaseVel().length() < kSettleSpeed && body.getBaseOmega().length() < kSettleRate;
    quiet = still ? quiet + 1 : 0;
  }
  const btTransform root = robot_.base_link_world_transform();
  const btVector3 forward = root.getBasis().getColumn(0);
  const double yaw = std::atan2(forward.y(), forward.x());
  const btVector3 axle = root * axle_centre_;
  // Turn about the axle centre by (theta - yaw), then move it onto (x, y), keeping its
  // height above the terrain.
  const TerrainConfig& terrain = world_.physics().terrain;
  const double height = axle.z() + (terrain_height(terrain, pose.x, pose.y) -
                                    terrain_height(terrain, axle.x(), axle.y()));
  const btTransform turn(btQuaternion(btVector3(0, 0, 1), pose.theta - yaw), btVector3(0, 0, 0));
  btTransform moved = turn * btTransform(root.getBasis(), root.getOrigin() - axle);
  moved.setOrigin(moved.getOrigin() + btVector3(pose.x, pose.y, height));
  body.setBaseWorldTransform(moved * robot_.base_inertial_frame());
  body.setBaseVel(btVector3(0, 0, 0));
  body.setBaseOmega(btVector3(0, 0, 0));
  for (int link = 0; link < body.getNumLinks(); ++link) {
    body.setJointVel(link, 0.0);
  }
  for (const DrivenWheel& wheel : wheels) body.setJointPos(wheel.link.link, 0.0);
  robot_.update_transforms();
}

void RobotPlacement::set_velocity(const BodyVelocity& velocity,
                                  const std::vector<DrivenWheel>& wheels,
                                  const std::array<double, 2>& true_radius) {
  btMultiBody& body = robot_.body();
  const btTransform base_link = robot_.base_link_world_transform();
  const btVector3 omega(0, 0, velocity.w);
  const btVector3 forward = base_link.getBasis() * btVector3(velocity.v, 0, 0);
  const btVector3 com_from_axle =
      base_link.getBasis() * (robot_.base_inertial_frame().getOrigin() - axle_centre_);
  body.setBaseVel(forward + omega.cross(com_from_axle));
  body.setBaseOmega(omega);
  // Each wheel rolls at its pivot's forward speed v - w (y - y_c).
  for (const DrivenWheel& wheel : wheels) {
    const btVector3 pivot = robot_.joint_pivot_in_base(wheel.link.link);
    const double rolling = velocity.v - velocity.w * (pivot.y() - axle_centre_.y());
    body.setJointVel(wheel.link.link,
                     wheel.link.sign * rolling / true_radius[wheel.link.left ? 0 : 1]);
  }
  // Swivels trail along their pivot's velocity (body frame: v - w p_y, w p_x).
  for (int link = 0; link < body.getNumLinks(); ++link) {
    const bool driven = std::any_of(wheels.begin(), wheels.end(),
                                    [&](const DrivenWheel& w) { return w.link.link == link; });
    // A vertical prismatic joint (a fixed caster's mount) slides, it does not swivel.
    if (driven || robot_.parent_link(link) != -1 ||
        body.getLink(link).m_jointType == btMultibodyLink::ePrismatic) {
      continue;
    }
    const btVector3 axis = robot_.joint_axis_in_base(link);
    if (std::abs(axis.z()) < 0.99) continue;
    const btVector3 pivot = robot_.joint_pivot_in_base(link) - axle_centre_;
    const double vx = velocity.v - velocity.w * pivot.y();
    const double vy = velocity.w * pivot.x();
    if (std::hypot(vx, vy) < 1e-9) continue;
    body.setJointPos(link, std::atan2(vy, vx) * (axis.z() > 0.0 ? 1.0 : -1.0));
  }
}

}  // namespace wmr
