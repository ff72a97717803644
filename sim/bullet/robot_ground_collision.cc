#include "sim/bullet/robot_ground_collision.h"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btAabbUtil2.h>

#include <algorithm>

namespace wmr {
namespace {

const btMultiBody* robot_of(const btCollisionObject* object) {
  const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(object);
  return collider ? collider->m_multiBody : nullptr;
}

bool is_ground(const btCollisionObject* object) {
  return btRigidBody::upcast(object) != nullptr && object->isStaticObject() &&
         !object->isKinematicObject();
}

/// Whether Bullet's broadphase would pair the two (its default filter test).
bool broadphase_pairs(const btCollisionObject& a, const btCollisionObject& b) {
  const btBroadphaseProxy* pa = a.getBroadphaseHandle();
  const btBroadphaseProxy* pb = b.getBroadphaseHandle();
  return pa && pb && (pa->m_collisionFilterGroup & pb->m_collisionFilterMask) != 0 &&
         (pb->m_collisionFilterGroup & pa->m_collisionFilterMask) != 0;
}

/// A child a plane's contact is found for in closed form: implicit convex shapes, which
/// Bullet's convex-plane algorithm gives one point without perturbation.
bool closed_form_child(const btCollisionShape& shape) {
  return shape.isConvex() && !shape.isPolyhedral();
}

/// The robot collider's bounding box as the broadphase would hold it: grown by the
/// contact breaking threshold (btCollisionWorld::updateSingleAabb).
void broadphase_aabb(const btCollisionObject& object, btVector3& min, btVector3& max) {
  object.getCollisionShape()->getAabb(object.getWorldTransform(), min, max);
  const btVector3 grow(gContactBreakingThreshold, gContactBreakingThreshold,
                       gContactBreakingThreshold);
  min -= grow;
  max += grow;
}

void free_algorithm(btDispatcher& dispatcher, btCollisionAlgorithm*& algorithm) {
  if (algorithm == nullptr) return;
  algorithm->~btCollisionAlgorithm();
  dispatcher.freeCollisionAlgorithm(algorithm);
  algorithm = nullptr;
}

}  // namespace

RobotGroundCollision::~RobotGroundCollision() { clear(); }

bool RobotGroundCollision::covers(const btCollisionWorld& world) {
  const btMultiBody* robot = nullptr;
  bool ground = false;
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* object = objects[i];
    if (const btMultiBody* body = robot_of(object)) {
      // Pairs between the robot's own links are not made here.
      if ((robot != nullptr && body != robot) || body->hasSelfCollision()) return false;
      robot = body;
    } else if (is_ground(object)) {
      ground = true;
    } else {
      return false;
    }
  }
  return robot != nullptr && ground;
}

void RobotGroundCollision::clear() {
  if (world_ == nullptr) return;
  for (Pair& pair : pairs_) {
    free_algorithm(*world_->getDispatcher(), pair.algorithm);
    free_children(*world_, pair);
  }
  pairs_.clear();
  objects_.clear();
  world_ = nullptr;
}

void RobotGroundCollision::free_children(btCollisionWorld& world, Pair& pair) {
  btDispatcher& dispatcher = *world.getDispatcher();
  for (PlaneChild& child : pair.children) {
    free_algorithm(dispatcher, child.algorithm);
    if (child.manifold) dispatcher.releaseManifold(child.manifold);
  }
  pair.children.clear();
}

void RobotGroundCollision::make_pairs(btCollisionWorld& world) {
  clear();
  world_ = &world;
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  std::vector<btCollisionObject*> grounds, robots;
  for (int i = 0; i < objects.size(); ++i) {
    objects_.push_back(objects[i]);
    (robot_of(objects[i]) ? robots : grounds).push_back(objects[i]);
  }
  for (btCollisionObject* ground : grounds) {
    for (btCollisionObject* robot : robots) {
      if (!broadphase_pairs(*ground, *robot)) continue;
      Pair pair;
      pair.robot_first =
          robot->getBroadphaseHandle()->m_uniqueId < ground->getBroadphaseHandle()->m_uniqueId;
      pair.first = pair.robot_first ? robot : ground;
      pair.second = pair.robot_first ? ground : robot;
      const btCollisionShape* shape = robot->getCollisionShape();
      pair.plane = ground->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE &&
                   shape->isCompound() &&
                   static_cast<const btCompoundShape*>(shape)->getDynamicAabbTree() == nullptr;
      pairs_.push_back(std::move(pair));
    }
  }
  // Bullet's deterministic pair cache visits pairs sorted by their proxies' ids.
  std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) {
    const int a0 = a.first->getBroadphaseHandle()->m_uniqueId;
    const int b0 = b.first->getBroadphaseHandle()->m_uniqueId;
    if (a0 != b0) return a0 < b0;
    return a.second->getBroadphaseHandle()->m_uniqueId <
           b.second->getBroadphaseHandle()->m_uniqueId;
  });
}

void RobotGroundCollision::detect(btCollisionWorld& world) {
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  bool same = world_ == &world && objects_.size() == static_cast<std::size_t>(objects.size());
  for (int i = 0; same && i < objects.size(); ++i)
    same = objects_[static_cast<std::size_t>(i)] == objects[i];
  if (!same) make_pairs(world);
  btDispatcher& dispatcher = *world.getDispatcher();
  for (Pair& pair : pairs_) {
    // Bullet's near callback: a pair that needs no collision (both asleep, or filtered by
    // checkCollideWith) is left as it is.
    if (!dispatcher.needsCollision(pair.first, pair.second)) continue;
    if (pair.plane) {
      collide_plane(world, pair);
    } else {
      collide_generic(world, pair);
    }
  }
}

void RobotGroundCollision::collide_plane(btCollisionWorld& world, Pair& pair) {
  btDispatcher& dispatcher = *world.getDispatcher();
  const btDispatcherInfo& info = world.getDispatchInfo();
  btCollisionObject* robot = pair.robot_first ? pair.first : pair.second;
  btCollisionObject* plane = pair.robot_first ? pair.second : pair.first;
  const auto& compound = *static_cast<const btCompoundShape*>(robot->getCollisionShape());
  const auto& plane_shape = *static_cast<const btStaticPlaneShape*>(plane->getCollisionShape());
  const btTransform& robot_pose = robot->getWorldTransform();
  const btTransform& plane_pose = plane->getWorldTransform();
  btCollisionObjectWrapper robot_wrap(nullptr, &compound, robot, robot_pose, -1, -1);
  btCollisionObjectWrapper plane_wrap(nullptr, &plane_shape, plane, plane_pose, -1, -1);
  btManifoldResult result(pair.robot_first ? &robot_wrap : &plane_wrap,
                          pair.robot_first ? &plane_wrap : &robot_wrap);
  const int children = compound.getNumChildShapes();

  if (pair.compound_revision != compound.getUpdateRevision()) {
    free_children(world, pair);
    pair.compound_revision = compound.getUpdateRevision();
    // What btCompoundCollisionAlgorithm's constructor makes, child by child: a closed-form
    // child's manifold as btConvexPlaneCollisionAlgorithm's constructor would make it.
    pair.children.resize(static_cast<std::size_t>(children));
    for (int i = 0; i < children; ++i) {
      PlaneChild& child = pair.children[static_cast<std::size_t>(i)];
      const btCollisionShape* shape = compound.getChildShape(i);
      if (closed_form_child(*shape)) {
        if (dispatcher.needsCollision(robot, plane)) {
          child.manifold = dispatcher.getNewManifold(robot, plane);
        }
      } else {
        btCollisionObjectWrapper child_wrap(&robot_wrap, shape, robot, robot_pose, -1, i);
        child.algorithm = dispatcher.findAlgorithm(&child_wrap, &plane_wrap, nullptr,
                                                   BT_CONTACT_POINT_ALGORITHMS);
      }
    }
  }

  // First the points of every child's manifold moved to this step's poses.
  for (PlaneChild& child : pair.children) {
    if (child.algorithm) {
      manifolds_.resize(0);
      child.algorithm->getAllContactManifolds(manifolds_);
      for (int m = 0; m < manifolds_.size(); ++m) {
        if (manifolds_[m]->getNumContacts() == 0) continue;
        result.setPersistentManifold(manifolds_[m]);
        result.refreshContactPoints();
      }
    } else if (child.manifold && child.manifold->getNumContacts() > 0) {
      result.setPersistentManifold(child.manifold);
      result.refreshContactPoints();
    }
  }

  // Then each child's new point (a plane's bounding box holds every child's).
  const btVector3& normal = plane_shape.getPlaneNormal();
  const btScalar constant = plane_shape.getPlaneConstant();
  for (int i = 0; i < children; ++i) {
    PlaneChild& child = pair.children[static_cast<std::size_t>(i)];
    const btCollisionShape* shape = compound.getChildShape(i);
    const btTransform& child_pose = compound.getChildTransform(i);
    const btTransform child_world = robot_pose * child_pose;
    btCollisionObjectWrapper child_wrap(&robot_wrap, shape, robot, child_world, child_pose, -1, i);
    const btCollisionObjectWrapper* saved =
        pair.robot_first ? result.getBody0Wrap() : result.getBody1Wrap();
    if (pair.robot_first) {
      result.setBody0Wrap(&child_wrap);
      result.setShapeIdentifiersA(-1, i);
    } else {
      result.setBody1Wrap(&child_wrap);
      result.setShapeIdentifiersB(-1, i);
    }
    if (child.algorithm) {
      child.algorithm->processCollision(&child_wrap, &plane_wrap, info, &result);
    } else if (child.manifold) {
      // btConvexPlaneCollisionAlgorithm::processCollision for an implicit shape.
      const btTransform plane_in_child = child_world.inverse() * plane_pose;
      const btTransform child_in_plane = plane_pose.inverse() * child_world;
      const btVector3 vertex = static_cast<const btConvexShape*>(shape)->localGetSupportingVertex(
          plane_in_child.getBasis() * -normal);
      const btVector3 in_plane = child_in_plane(vertex);
      const btScalar distance = normal.dot(in_plane) - constant;
      result.setPersistentManifold(child.manifold);
      if (distance <
          child.manifold->getContactBreakingThreshold() + result.m_closestPointDistanceThreshold) {
        const btVector3 on_plane = plane_pose * (in_plane - distance * normal);
        result.addContactPoint(plane_pose.getBasis() * normal, on_plane, distance);
      }
      if (child.manifold->getNumContacts() > 0) result.refreshContactPoints();
    }
    if (pair.robot_first) {
      result.setBody0Wrap(saved);
    } else {
      result.setBody1Wrap(saved);
    }
  }
}

void RobotGroundCollision::collide_generic(btCollisionWorld& world, Pair& pair) {
  btDispatcher& dispatcher = *world.getDispatcher();
  btCollisionObject* robot = pair.robot_first ? pair.first : pair.second;
  btCollisionObject* ground = pair.robot_first ? pair.second : pair.first;
  // The pair exists while the boxes overlap; the ground's box is the broadphase's own.
  btVector3 robot_min, robot_max;
  broadphase_aabb(*robot, robot_min, robot_max);
  const btBroadphaseProxy& ground_proxy = *ground->getBroadphaseHandle();
  if (!TestAabbAgainstAabb2(robot_min, robot_max, ground_proxy.m_aabbMin, ground_proxy.m_aabbMax)) {
    free_algorithm(dispatcher, pair.algorithm);
    return;
  }
  btCollisionObjectWrapper first(nullptr, pair.first->getCollisionShape(), pair.first,
                                 pair.first->getWorldTransform(), -1, -1);
  btCollisionObjectWrapper second(nullptr, pair.second->getCollisionShape(), pair.second,
                                  pair.second->getWorldTransform(), -1, -1);
  if (pair.algorithm == nullptr) {
    pair.algorithm =
        dispatcher.findAlgorithm(&first, &second, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  }
  if (pair.algorithm == nullptr) return;
  btManifoldResult result(&first, &second);
  pair.algorithm->processCollision(&first, &second, world.getDispatchInfo(), &result);
}

}  // namespace wmr
