#include "sim/bullet/joint_dynamics.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <algorithm>

namespace wmr {

JointDynamics::JointDynamics(const UrdfMultibody& robot, const std::vector<int>& drive_links,
                             double dt, btMultiBodyDynamicsWorld& world)
    : world_(&world), dt_(dt) {
  const btMultiBody& body = robot.body();
  for (int link = 0; link < body.getNumLinks(); ++link) {
    const UrdfJointDynamics& dynamics = robot.joint_dynamics(link);
    const bool drive = std::find(drive_links.begin(), drive_links.end(), link) != drive_links.end();
    if (dynamics.damping > 0.0 && !drive) {
      const btMultibodyLink& part = body.getLink(link);
      double inertia = body.getLinkMass(link);
      if (part.m_jointType == btMultibodyLink::eRevolute) {
        // About the axis through the centre of mass, from the principal moments.
        const btVector3 axis = part.getAxisTop(0);
        const btVector3 principal = body.getLinkInertia(link);
        inertia = principal.x() * axis.x() * axis.x() + principal.y() * axis.y() * axis.y() +
                  principal.z() * axis.z() * axis.z();
      }
      damped_.push_back({link, dynamics.damping, inertia});
    }
    if (dynamics.friction > 0.0) {
      auto motor = std::make_unique<btMultiBodyJointMotor>(
          const_cast<btMultiBody*>(&body), link, /*desiredVelocity=*/0.0, dynamics.friction * dt);
      world.addMultiBodyConstraint(motor.get());
      friction_.push_back(std::move(motor));
    }
  }
}

JointDynamics::~JointDynamics() {
  for (const auto& motor : friction_) world_->removeMultiBodyConstraint(motor.get());
}

void JointDynamics::apply(btMultiBody& body) const {
  for (const DampedJoint& joint : damped_) {
    const double speed = body.getJointVel(joint.link);
    body.addJointTorque(joint.link,
                        -joint.damping * speed / (1.0 + joint.damping * dt_ / joint.inertia));
  }
}

}  // namespace wmr
