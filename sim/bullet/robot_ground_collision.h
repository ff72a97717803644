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
/// and no compound algorithm between a robot's collider and a plane.
///
/// The pairs are fixed: every robot collider with every ground body, in the order Bullet's
/// deterministic pair cache visits them (by broadphase proxy id). For a plane (the level
/// ground, a slope, the plane around a heightfield) each child of a robot's compound that
/// is an implicit convex shape (sphere, cylinder, capsule, cone) gets its contact in closed
/// form, the point of the child deepest below the plane, as btConvexPlaneCollisionAlgorithm
/// finds it (support vertex with margin; no perturbed extra points, which Bullet gives only
/// polyhedral shapes), into one manifold per child that is refreshed before and after, as
/// btCompoundCollisionAlgorithm and that algorithm do. A polyhedral or mesh child keeps
/// Bullet's own algorithm for it. A heightfield or the obstacles' compound takes Bullet's
/// algorithm for the whole pair, run while the two bounding boxes (grown by the contact
/// breaking threshold, as the broadphase grows them) overlap and freed, with its manifolds,
/// when they stop, as the pair cache would. Every point goes through btManifoldResult, so
/// the manifolds hold what Bullet's pipeline would put in them: the same points, combined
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
  /// A child of a robot's compound against a plane.
  struct PlaneChild {
    btPersistentManifold* manifold{nullptr};   // closed form: its own manifold (or none)
    btCollisionAlgorithm* algorithm{nullptr};  // otherwise Bullet's for the child
  };
  struct Pair {
    btCollisionObject* first{nullptr};   // the lower proxy id: body 0 of Bullet's pair
    btCollisionObject* second{nullptr};  // the higher
    bool robot_first{false};
    bool plane{false};  // children in closed form where they can be, else the whole pair
    std::vector<PlaneChild> children;
    int compound_revision{-1};  // the robot compound's update revision the children were made for
    btCollisionAlgorithm* algorithm{nullptr};  // the whole pair's, while its boxes overlap
  };

  void make_pairs(btCollisionWorld& world);
  void free_children(btCollisionWorld& world, Pair& pair);
  void collide_plane(btCollisionWorld& world, Pair& pair);
  void collide_generic(btCollisionWorld& world, Pair& pair);

  btCollisionWorld* world_{nullptr};
  std::vector<const btCollisionObject*> objects_;  // the world's objects the pairs were made for
  std::vector<Pair> pairs_;
  btAlignedObjectArray<btPersistentManifold*> manifolds_;  // scratch: a child algorithm's
};

}  // namespace wmr
