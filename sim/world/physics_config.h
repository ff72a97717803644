#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/world/terrain_config.h"

namespace wmr {

/// An axis-aligned rectangle of the ground with its own friction coefficient.
struct FrictionPatch {
  double x_min{0.0};     // [m]
  double x_max{0.0};     // [m]
  double y_min{0.0};     // [m]
  double y_max{0.0};     // [m]
  double friction{0.8};  // Coulomb coefficient of the ground there [-], >= 0
};

/// How the contacts of the robot with the ground are found. Both find the same points:
/// kDirect skips Bullet's broadphase and pair cache and computes a plane's contacts, and a
/// sphere's on a heightfield, in closed form (RobotGroundCollision); kBullet is Bullet's
/// generic pipeline, kept to compare with.
enum class CollisionDetection { kDirect, kBullet };

/// The world the robot drives in (dt also paces the kinematic plant).
struct PhysicsConfig {
  double dt{0.001};                             // physics step [s], > 0
  double ground_friction{0.8};                  // Coulomb coefficient of the ground [-], >= 0
  std::vector<FrictionPatch> friction_patches;  // later entries win where they overlap
  std::map<std::string, double> link_friction;  // robot-side coefficient per link [-], >= 0;
                                                // overrides the URDF's, others 1.0
  TerrainConfig terrain;                        // the ground's shape (flat: the plane z = 0)
  std::vector<ObstacleConfig> obstacles;        // static boxes on the ground
  CollisionDetection collision{CollisionDetection::kDirect};
};

}  // namespace wmr
