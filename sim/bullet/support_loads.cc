#include "sim/bullet/support_loads.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Dense>
#include <algorithm>
#include <map>

#include "sim/bullet/robot_ground_contacts.h"

namespace wmr {

SupportLoads read_support_loads(const UrdfMultibody& robot, const GroundWorld& world,
                                const std::vector<DrivenWheel>& wheels) {
  struct Support {
    double force{0.0};                // [N]
    btVector3 position_sum{0, 0, 0};  // of its contact points [m]
    int points{0};
    bool drive_wheel{false};
  };
  std::map<std::string, Support> supports;  // by URDF link: a deterministic order
  const double dt = world.physics().dt;
  for_each_robot_ground_contact(robot, world, [&](const RobotGroundContact& c) {
    const btManifoldPoint& point = c.point;
    Support& support = supports[robot.urdf_link_of(c.robot_collider, c.robot_index)];
    support.force += c.sign * point.m_normalWorldOnB.z() * point.m_appliedImpulse / dt;
    support.position_sum += point.getPositionWorldOnB();
    ++support.points;
    support.drive_wheel = std::any_of(wheels.begin(), wheels.end(),
                                      [&](const DrivenWheel& w) { return w.link.link == c.link; });
  });
  // A drive wheel off the ground (no contact point: a chassis standing on casters some
  // millimetres lower than its wheels) is still a support of the rigid split, under its hub.
  const btMultiBody& body = robot.body();
  for (const DrivenWheel& wheel : wheels) {
    const btMultiBodyLinkCollider* collider = body.getLink(wheel.link.link).m_collider;
    Support& support = supports[robot.urdf_link_of(collider, 0)];
    support.drive_wheel = true;
    if (support.points > 0) continue;
    support.position_sum = body.localPosToWorld(wheel.link.link, btVector3(0, 0, 0));
    support.points = 1;
  }
  SupportLoads loads;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();  // sum [1 x y]^T [1 x y] over supports
  std::vector<Eigen::Vector3d> rows;
  double weight = 0.0;
  for (const auto& [name, support] : supports) {
    weight += support.force;
    if (support.drive_wheel) {
      loads.drive_wheels += support.force;
    } else {
      loads.others.push_back({name, support.force});
    }
    const btVector3 at = support.position_sum / support.points;
    rows.emplace_back(1.0, at.x(), at.y());
    normal += rows.back() * rows.back().transpose();
  }
  // The centre of mass: each Bullet link frame sits at its link's.
  btVector3 com = body.getBasePos() * body.getBaseMass();
  double mass = body.getBaseMass();
  for (int i = 0; i < body.getNumLinks(); ++i) {
    com += body.localPosToWorld(i, btVector3(0, 0, 0)) * body.getLinkMass(i);
    mass += body.getLinkMass(i);
  }
  com /= mass;
  loads.drive_wheels_rigid = weight;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
  if (lu.rank() == 3) {
    const Eigen::Vector3d coefficients = lu.solve(weight * Eigen::Vector3d(1.0, com.x(), com.y()));
    loads.drive_wheels_rigid = 0.0;
    std::size_t k = 0;
    for (const auto& [name, support] : supports) {
      if (support.drive_wheel) loads.drive_wheels_rigid += rows[k].dot(coefficients);
      ++k;
    }
  }
  return loads;
}

}  // namespace wmr
