#include "sim/bullet/heading_frame.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>

namespace wmr {

void HeadingFrame::realign(UrdfMultibody& robot, GroundWorld& world) {
  btMultiBody& body = robot.body();
  const btTransform root = robot.base_link_world_transform();
  const btVector3 forward = root.getBasis().getColumn(0);
  const double yaw = std::atan2(forward.y(), forward.x());
  if (yaw == 0.0) return;
  const btVector3 pivot(root.getOrigin().x(), root.getOrigin().y(), 0.0);
  const btTransform turn = btTransform(btQuaternion::getIdentity(), pivot) *
                           btTransform(btQuaternion(btVector3(0, 0, 1), -yaw)) *
                           btTransform(btQuaternion::getIdentity(), -pivot);
  body.setBaseWorldTransform(turn * body.getBaseWorldTransform());
  body.setBaseVel(turn.getBasis() * body.getBaseVel());
  body.setBaseOmega(turn.getBasis() * body.getBaseOmega());
  robot.update_collider_transforms();  // the next step's collision detection reads them
  world_from_sim_ = world_from_sim_ * turn.inverse();
  world.set_world_from_sim(world_from_sim_);
}

}  // namespace wmr
