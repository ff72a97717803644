#include "sim/bullet/disturbance_wrenches.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <optional>
#include <string>

#include "sim/io/input_error.h"

namespace wmr {
namespace {

/// The Bullet body (-1: the base) that holds URDF link `name`: fixed joints are merged
/// into their parent's body. Throws InputError for a link the robot does not have.
int body_of_link(const RobotModel& robot, const UrdfMultibody& built, const std::string& name) {
  urdf::LinkConstSharedPtr link = robot.urdf->getLink(name);
  if (!link) {
    throw InputError("disturbances: link " + name + " is not in " + robot.source.string());
  }
  for (;;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) return -1;
    if (const std::optional<int> body = built.link_of_joint(joint->name)) return *body;
    link = robot.urdf->getLink(joint->parent_link_name);
  }
}

}  // namespace

DisturbanceWrenches::DisturbanceWrenches(const std::vector<DisturbanceConfig>& disturbances,
                                         double dt, std::uint64_t seed)
    : schedule_(disturbances, dt, seed) {}

void DisturbanceWrenches::attach(const RobotModel& robot, const UrdfMultibody& built) {
  bodies_.clear();
  for (const DisturbanceConfig& d : schedule_.disturbances()) {
    bodies_.push_back(d.link.empty() ? -1 : body_of_link(robot, built, d.link));
  }
}

void DisturbanceWrenches::apply(long step, const btTransform& world_from_sim, UrdfMultibody& built,
                                std::array<double, 3>* force, std::array<double, 3>* torque) {
  if (bodies_.empty()) return;  // no work in the stepping loop of an undisturbed run
  schedule_.update(step);
  btMultiBody& body = built.body();
  const btMatrix3x3 sim_from_world = world_from_sim.getBasis().transpose();
  btVector3 force_sum(0, 0, 0), torque_sum(0, 0, 0);  // in the world frame
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const DisturbanceConfig& d = schedule_.disturbances()[i];
    const std::array<double, 3>& v = schedule_.value(i);
    if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0) continue;
    const int target = bodies_[i];
    btVector3 in_sim(v[0], v[1], v[2]);
    if (d.frame == DisturbanceConfig::Frame::kBody) {
      // The base link's axes; a link's body's principal axes (its URDF axes when its
      // inertia tensor is diagonal, urdf_multibody_builder.h), from the base pose and the
      // joints' rotations (the links' cached world transforms are stale after the frame
      // turned, until Bullet's next step).
      in_sim = (target < 0 ? built.base_link_world_transform().getBasis()
                           : body.localFrameToWorld(target, btMatrix3x3::getIdentity())) *
               in_sim;
    } else {
      in_sim = sim_from_world * in_sim;
    }
    const bool is_torque = d.type == DisturbanceConfig::Type::kTorque;
    if (target < 0) {
      is_torque ? body.addBaseTorque(in_sim) : body.addBaseForce(in_sim);
    } else {
      is_torque ? body.addLinkTorque(target, in_sim) : body.addLinkForce(target, in_sim);
    }
    (is_torque ? torque_sum : force_sum) += world_from_sim.getBasis() * in_sim;
  }
  *force = {force_sum.x(), force_sum.y(), force_sum.z()};
  *torque = {torque_sum.x(), torque_sum.y(), torque_sum.z()};
}

}  // namespace wmr
