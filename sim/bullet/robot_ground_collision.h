#pragma once

#include <LinearMath/btAlignedObjectArray.h>

#include <vector>

class btCollisionAlgorithm;
class btCollisionObject;
class btCollisionWorld;
class btPersistentManifold;

namespace wmr {

/// Collision detection for a world of one robot on a static ground, without Bullet's
/// generic pipeline: no broadphase AABB updates, overlapping-pair cache or dispatcher walk,
/// no compound algorithm, and no collision algorithm made and freed per heightfield triangle.
///
/// The pairs are fixed: every robot collider with every ground body, in the order Bullet's
/// deterministic pair cache visits them (by broadphase proxy id). A robot compound's
/// children against a plane (the level ground, a slope, the plane around a heightfield) or
/// a heightfield are taken one by one, as btCompoundCollisionAlgorithm takes them: each
/// child's manifold refreshed first, then each child whose bounding box meets the ground's
/// collided, then the children that no longer meet it dropped with their manifolds. In
/// closed form:
/// - an implicit convex child (sphere, cylinder, capsule, cone) on a plane: its support
///   point below the plane, as btConvexPlaneCollisionAlgorithm finds it (Bullet perturbs
///   only polyhedral shapes for extra points);
/// - a sphere on a heightfield: the heightfield's triangles under the sphere's bounding box
///   (btHeightfieldTerrainShape::processAllTriangles, the sample heights), those the
///   sphere's centre lies within its radius and the breaking threshold of, each through
///   Bullet's closed-form SphereTriangleDetector, as btConvexConcaveCollisionAlgorithm and
///   btSphereTriangleCollisionAlgorithm find them.
/// Every other child keeps Bullet's own algorithm for it, and every other ground body (the
/// obstacles' compound) Bullet's algorithm for the whole pair. A heightfield's or the
/// obstacles' pair exists while the two bounding boxes (grown by the contact breaking
/// threshold, as the broadphase grows them) overlap and is freed, with its manifolds, when
/// they stop, as the pair cache would. Every point goes through btManifoldResult, so the
/// manifolds hold what Bullet's pipeline would put in them: the same points, combined
/// friction and contact flags, and the same manifold order in the dispatcher.
///
/// Robot colliders' broadphase bounding boxes are not kept up to date (nothing queries
/// them: the ray tests of placement skip the robot).
class RobotGroundCollision {
 public:
  RobotGroundCollision() = default;
  ~RobotGroundCollision();
  RobotGroundCollision(const RobotGroundCollision&) = delete;
  RobotGroundCollision& operator=(const RobotGroundCollision&) = delete;

  /// Whether `world` is one this handles: every collision object a static rigid body or a
  /// link collider of one and the same multibody without self-collision, with at least
  /// one of each.
  static bool covers(const btCollisionWorld& world);

  /// This step's contacts of every robot-ground pair of `world`, into the dispatcher's
  /// manifolds. REQUIRES covers(world). The pairs are made on first use and again when the
  /// world's collision objects change.
  void detect(btCollisionWorld& world);

  /// Frees every pair's algorithms and manifolds (the dispatcher must still exist).
  void clear();

 private:
  /// What a child of a robot's compound is collided by, against a plane or heightfield.
  struct Child {
    bool made{false};                          // Bullet would hold an algorithm for it now
    btPersistentManifold* manifold{nullptr};   // closed form: its own manifold (or none)
    btCollisionAlgorithm* algorithm{nullptr};  // otherwise Bullet's for the child
  };
  enum class Ground { kPlane, kHeightfield, kOther };
  struct Pair {
    btCollisionObject* first{nullptr};   // the lower proxy id: body 0 of Bullet's pair
    btCollisionObject* second{nullptr};  // the higher
    bool robot_first{false};
    Ground ground{Ground::kOther};  // kOther: Bullet's algorithm for the whole pair
    bool exists{false};             // the broadphase would hold the pair (boxes overlap)
    std::vector<Child> children;
    int compound_revision{-1};  // the robot compound's update revision the children were made for
    btCollisionAlgorithm* algorithm{nullptr};  // kOther: the whole pair's
  };

  void make_pairs(btCollisionWorld& world);
  /// Whether the robot's collider and the ground's boxes overlap as the broadphase holds
  /// them (always for a plane).
  static bool boxes_overlap(const Pair& pair);
  void make_child(btCollisionWorld& world, const Pair& pair, int index, Child& child);
  void free_child(btCollisionWorld& world, Child& child);
  void free_pair(btCollisionWorld& world, Pair& pair);
  void collide_children(btCollisionWorld& world, Pair& pair);
  void collide_whole_pair(btCollisionWorld& world, Pair& pair);

  btCollisionWorld* world_{nullptr};
  std::vector<const btCollisionObject*> objects_;  // the world's objects the pairs were made for
  std::vector<Pair> pairs_;
  btAlignedObjectArray<btPersistentManifold*> manifolds_;  // scratch: a child algorithm's
};

}  // namespace wmr
