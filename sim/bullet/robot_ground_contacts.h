#pragma once

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <optional>

#include "sim/bullet/ground_world.h"
#include "sim/bullet/urdf_multibody_builder.h"

namespace wmr {

/// One contact point between a robot link and the world, as the last step left it.
struct RobotGroundContact {
  const btManifoldPoint& point;
  const btCollisionObject* robot_collider;  // the robot's side
  int link;                                 // the multibody link of robot_collider
  int robot_index;                          // the point's child-shape index on the robot's side
  double sign;  // +1 when normalWorldOnB points into the robot (the robot is body A)
};

/// Calls visit(const RobotGroundContact&) for every contact point between the robot and
/// anything of the world (ground, terrain, obstacles), manifold by manifold: the one walk
/// that the state readout and the support loads share.
template <class Visit>
void for_each_robot_ground_contact(const UrdfMultibody& robot, const GroundWorld& world,
                                   Visit&& visit) {
  btDispatcher* dispatcher = const_cast<btMultiBodyDynamicsWorld&>(world.world()).getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const std::optional<int> link_a = robot.link_of_collider(manifold->getBody0());
    const std::optional<int> link_b = robot.link_of_collider(manifold->getBody1());
    if (link_a.has_value() == link_b.has_value()) continue;  // not robot-versus-world
    const btCollisionObject* collider = link_a ? manifold->getBody0() : manifold->getBody1();
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      visit(RobotGroundContact{point, collider, link_a ? *link_a : *link_b,
                               link_a ? point.m_index0 : point.m_index1, link_a ? 1.0 : -1.0});
    }
  }
}

}  // namespace wmr
