#include "sim/bullet/robot_ground_collision.h"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/SphereTriangleDetector.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btAabbUtil2.h>

#include <algorithm>
#include <cmath>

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

/// Whether a child's contacts with this kind of ground are found in closed form: on a
/// plane, implicit convex shapes (which Bullet's convex-plane algorithm gives one point
/// without perturbation); on a heightfield, spheres.
bool closed_form_child(bool plane, const btCollisionShape& shape) {
  return plane ? shape.isConvex() && !shape.isPolyhedral()
               : shape.getShapeType() == SPHERE_SHAPE_PROXYTYPE;
}

/// A sphere's contacts with the heightfield's triangles under it, as Bullet's
/// convex-concave callback and sphere-triangle algorithm report them, without making and
/// freeing an algorithm, a wrapper and a shape per triangle. A triangle outside the
/// sphere's box grown by the field's margin is skipped, as Bullet skips it, and so is one
/// whose plane lies farther from the centre than the radius and the threshold (it cannot
/// touch: Bullet's own early out); the rest go through Bullet's closed-form
/// SphereTriangleDetector.
class SphereOnTriangles final : public btTriangleCallback {
 public:
  SphereOnTriangles(btSphereShape& sphere, const btTransform& sphere_world,
                    const btTransform& field_world, const btVector3& centre_in_field,
                    const btVector3& box_min, const btVector3& box_max, btScalar triangle_margin,
                    btScalar threshold, bool field_first, btManifoldResult& result)
      : sphere_(sphere),
        box_min_(box_min),
        box_max_(box_max),
        centre_(centre_in_field),
        margin_(triangle_margin),
        threshold_(threshold),
        reach_(sphere.getRadius() + threshold),
        field_first_(field_first),
        result_(result) {
    input_.m_maximumDistanceSquared = BT_LARGE_FLOAT;
    input_.m_transformA = sphere_world;
    input_.m_transformB = field_world;
  }

  void processTriangle(btVector3* vertices, int part, int index) override {
    if (!TestTriangleAgainstAabb2(vertices, box_min_, box_max_)) return;
    const btVector3 normal = (vertices[1] - vertices[0]).cross(vertices[2] - vertices[0]);
    const btScalar area2 = normal.length2();
    if (!(area2 >= SIMD_EPSILON * SIMD_EPSILON)) return;  // degenerate: the detector skips it
    // A hair beyond the reach, so that only triangles the detector would refuse are skipped.
    const btScalar distance = normal.dot(centre_ - vertices[0]) / std::sqrt(area2);
    if (std::abs(distance) > reach_ * (1.0 + 1e-9)) return;
    btTriangleShape triangle(vertices[0], vertices[1], vertices[2]);
    triangle.setMargin(margin_);
    if (field_first_) {
      result_.setShapeIdentifiersA(part, index);
    } else {
      result_.setShapeIdentifiersB(part, index);
    }
    SphereTriangleDetector detector(&sphere_, &triangle, threshold_);
    detector.getClosestPoints(input_, result_, nullptr, false);
  }

 private:
  btSphereShape& sphere_;
  btVector3 box_min_, box_max_;  // the sphere's, in the field's frame, grown by its margin
  btVector3 centre_;
  btScalar margin_, threshold_, reach_;
  bool field_first_;
  btManifoldResult& result_;
  btDiscreteCollisionDetectorInterface::ClosestPointInput input_;
};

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
  for (Pair& pair : pairs_) free_pair(*world_, pair);
  pairs_.clear();
  objects_.clear();
  world_ = nullptr;
}

void RobotGroundCollision::free_child(btCollisionWorld& world, Child& child) {
  btDispatcher& dispatcher = *world.getDispatcher();
  free_algorithm(dispatcher, child.algorithm);
  if (child.manifold) dispatcher.releaseManifold(child.manifold);
  child = Child{};
}

void RobotGroundCollision::free_pair(btCollisionWorld& world, Pair& pair) {
  free_algorithm(*world.getDispatcher(), pair.algorithm);
  for (Child& child : pair.children) free_child(world, child);
  pair.children.clear();
  pair.exists = false;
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
      const bool children =
          shape->isCompound() && static_cast<const btCompoundShape*>(shape)->getDynamicAabbTree() ==
                                     nullptr;  // a tree would visit the children in its own order
      const int type = ground->getCollisionShape()->getShapeType();
      if (children && type == STATIC_PLANE_PROXYTYPE) pair.ground = Ground::kPlane;
      if (children && type == TERRAIN_SHAPE_PROXYTYPE) pair.ground = Ground::kHeightfield;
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

bool RobotGroundCollision::boxes_overlap(const Pair& pair) {
  if (pair.ground == Ground::kPlane) return true;  // a plane's box holds everything
  const btCollisionObject* robot = pair.robot_first ? pair.first : pair.second;
  const btCollisionObject* ground = pair.robot_first ? pair.second : pair.first;
  btVector3 robot_min, robot_max;
  broadphase_aabb(*robot, robot_min, robot_max);
  const btBroadphaseProxy& proxy = *ground->getBroadphaseHandle();
  return TestAabbAgainstAabb2(robot_min, robot_max, proxy.m_aabbMin, proxy.m_aabbMax);
}

void RobotGroundCollision::detect(btCollisionWorld& world) {
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  bool same = world_ == &world && objects_.size() == static_cast<std::size_t>(objects.size());
  for (int i = 0; same && i < objects.size(); ++i)
    same = objects_[static_cast<std::size_t>(i)] == objects[i];
  if (!same) make_pairs(world);
  btDispatcher& dispatcher = *world.getDispatcher();
  for (Pair& pair : pairs_) {
    // The broadphase drops a pair, its algorithm and manifolds, once the boxes part.
    if (!boxes_overlap(pair)) {
      if (pair.exists) free_pair(world, pair);
      continue;
    }
    // Bullet's near callback: a pair that needs no collision (both asleep, or filtered by
    // checkCollideWith) is left as it is.
    if (!dispatcher.needsCollision(pair.first, pair.second)) continue;
    if (pair.ground == Ground::kOther) {
      collide_whole_pair(world, pair);
    } else {
      collide_children(world, pair);
    }
  }
}

void RobotGroundCollision::make_child(btCollisionWorld& world, const Pair& pair, int index,
                                      Child& child) {
  btDispatcher& dispatcher = *world.getDispatcher();
  btCollisionObject* robot = pair.robot_first ? pair.first : pair.second;
  btCollisionObject* ground = pair.robot_first ? pair.second : pair.first;
  const auto& compound = *static_cast<const btCompoundShape*>(robot->getCollisionShape());
  const btCollisionShape* shape = compound.getChildShape(index);
  child.made = true;
  if (closed_form_child(pair.ground == Ground::kPlane, *shape)) {
    // The manifold Bullet's convex-plane algorithm (when the two need collision) or
    // convex-concave callback would make.
    if (pair.ground != Ground::kPlane || dispatcher.needsCollision(robot, ground)) {
      child.manifold = dispatcher.getNewManifold(robot, ground);
    }
    return;
  }
  btCollisionObjectWrapper robot_wrap(nullptr, &compound, robot, robot->getWorldTransform(), -1,
                                      -1);
  btCollisionObjectWrapper child_wrap(&robot_wrap, shape, robot, robot->getWorldTransform(), -1,
                                      index);
  btCollisionObjectWrapper ground_wrap(nullptr, ground->getCollisionShape(), ground,
                                       ground->getWorldTransform(), -1, -1);
  child.algorithm =
      dispatcher.findAlgorithm(&child_wrap, &ground_wrap, nullptr, BT_CONTACT_POINT_ALGORITHMS);
}

void RobotGroundCollision::collide_children(btCollisionWorld& world, Pair& pair) {
  const btDispatcherInfo& info = world.getDispatchInfo();
  const bool plane = pair.ground == Ground::kPlane;
  btCollisionObject* robot = pair.robot_first ? pair.first : pair.second;
  btCollisionObject* ground = pair.robot_first ? pair.second : pair.first;
  const auto& compound = *static_cast<const btCompoundShape*>(robot->getCollisionShape());
  const btCollisionShape& ground_shape = *ground->getCollisionShape();
  const btTransform& robot_pose = robot->getWorldTransform();
  const btTransform& ground_pose = ground->getWorldTransform();
  btCollisionObjectWrapper robot_wrap(nullptr, &compound, robot, robot_pose, -1, -1);
  btCollisionObjectWrapper ground_wrap(nullptr, &ground_shape, ground, ground_pose, -1, -1);
  btManifoldResult result(pair.robot_first ? &robot_wrap : &ground_wrap,
                          pair.robot_first ? &ground_wrap : &robot_wrap);
  const int children = compound.getNumChildShapes();

  // What btCompoundCollisionAlgorithm's constructor makes: every child's algorithm.
  if (!pair.exists || pair.compound_revision != compound.getUpdateRevision()) {
    for (Child& child : pair.children) free_child(world, child);
    pair.children.assign(static_cast<std::size_t>(children), Child{});
    for (int i = 0; i < children; ++i) {
      make_child(world, pair, i, pair.children[static_cast<std::size_t>(i)]);
    }
    pair.compound_revision = compound.getUpdateRevision();
    pair.exists = true;
  }

  // First the points of every child's manifold moved to this step's poses.
  for (Child& child : pair.children) {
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

  // Then each child whose box meets the ground's (a plane's holds every child's).
  btVector3 ground_min, ground_max;
  if (!plane) ground_shape.getAabb(ground_pose, ground_min, ground_max);
  const auto meets_ground = [&](const btCollisionShape& shape, const btTransform& world_pose) {
    if (plane) return true;
    btVector3 min, max;
    shape.getAabb(world_pose, min, max);
    return TestAabbAgainstAabb2(min, max, ground_min, ground_max);
  };
  for (int i = 0; i < children; ++i) {
    Child& child = pair.children[static_cast<std::size_t>(i)];
    const btCollisionShape* shape = compound.getChildShape(i);
    const btTransform& child_pose = compound.getChildTransform(i);
    const btTransform child_world = robot_pose * child_pose;
    if (!meets_ground(*shape, child_world)) continue;
    if (!child.made) make_child(world, pair, i, child);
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
      child.algorithm->processCollision(&child_wrap, &ground_wrap, info, &result);
    } else if (child.manifold && plane) {
      // btConvexPlaneCollisionAlgorithm::processCollision for an implicit shape.
      const auto& plane_shape = static_cast<const btStaticPlaneShape&>(ground_shape);
      const btVector3& normal = plane_shape.getPlaneNormal();
      const btTransform plane_in_child = child_world.inverse() * ground_pose;
      const btTransform child_in_plane = ground_pose.inverse() * child_world;
      const btVector3 vertex = static_cast<const btConvexShape*>(shape)->localGetSupportingVertex(
          plane_in_child.getBasis() * -normal);
      const btVector3 in_plane = child_in_plane(vertex);
      const btScalar distance = normal.dot(in_plane) - plane_shape.getPlaneConstant();
      result.setPersistentManifold(child.manifold);
      if (distance <
          child.manifold->getContactBreakingThreshold() + result.m_closestPointDistanceThreshold) {
        const btVector3 on_plane = ground_pose * (in_plane - distance * normal);
        result.addContactPoint(ground_pose.getBasis() * normal, on_plane, distance);
      }
      if (child.manifold->getNumContacts() > 0) result.refreshContactPoints();
    } else if (child.manifold) {
      // btConvexConcaveCollisionAlgorithm::processCollision for a sphere: the triangles
      // under the sphere's box in the field's frame, grown by the field's margin.
      const auto& field = static_cast<const btHeightfieldTerrainShape&>(ground_shape);
      auto& sphere = const_cast<btSphereShape&>(static_cast<const btSphereShape&>(*shape));
      const btTransform sphere_in_field = ground_pose.inverse() * child_world;
      btVector3 min, max;
      sphere.getAabb(sphere_in_field, min, max);
      const btScalar grow = field.getMargin() + result.m_closestPointDistanceThreshold;
      min -= btVector3(grow, grow, grow);
      max += btVector3(grow, grow, grow);
      result.setPersistentManifold(child.manifold);
      SphereOnTriangles triangles(
          sphere, child_world, ground_pose, sphere_in_field.getOrigin(), min, max,
          field.getMargin(),
          child.manifold->getContactBreakingThreshold() + result.m_closestPointDistanceThreshold,
          !pair.robot_first, result);
      field.processAllTriangles(&triangles, min, max);
      result.refreshContactPoints();
    }
    if (pair.robot_first) {
      result.setBody0Wrap(saved);
    } else {
      result.setBody1Wrap(saved);
    }
  }

  // Last, the children whose boxes no longer meet the ground's lose their algorithm.
  if (plane) return;
  for (int i = 0; i < children; ++i) {
    Child& child = pair.children[static_cast<std::size_t>(i)];
    if (!child.made) continue;
    const btTransform child_world = robot_pose * compound.getChildTransform(i);
    if (!meets_ground(*compound.getChildShape(i), child_world)) free_child(world, child);
  }
}

void RobotGroundCollision::collide_whole_pair(btCollisionWorld& world, Pair& pair) {
  btDispatcher& dispatcher = *world.getDispatcher();
  btCollisionObjectWrapper first(nullptr, pair.first->getCollisionShape(), pair.first,
                                 pair.first->getWorldTransform(), -1, -1);
  btCollisionObjectWrapper second(nullptr, pair.second->getCollisionShape(), pair.second,
                                  pair.second->getWorldTransform(), -1, -1);
  if (pair.algorithm == nullptr) {
    pair.algorithm =
        dispatcher.findAlgorithm(&first, &second, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  }
  if (pair.algorithm == nullptr) return;
  pair.exists = true;
  btManifoldResult result(&first, &second);
  pair.algorithm->processCollision(&first, &second, world.getDispatchInfo(), &result);
}

}  // namespace wmr
