// Tests that the robot's contacts found directly (RobotGroundCollision: no broadphase, a
// plane's in closed form) are Bullet's generic pipeline's: the same points give the same
// physics to the bit on every kind of ground.

#include "sim/bullet/robot_ground_collision.h"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "sim/bullet/ground_world.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

std::vector<double> state_fields(const PlantState& s) {
  return {s.pose.x,
          s.pose.y,
          s.pose.theta,
          s.v,
          s.w,
          s.v_lat,
          s.wheel_angle_l,
          s.wheel_angle_r,
          s.normal_force_l,
          s.normal_force_r,
          s.normal_force_caster,
          s.z,
          s.roll,
          s.pitch,
          s.motor_current_l,
          s.tilt};
}

/// The plant's state after 3 s of varying wheel speeds, and whether its wheels touched the
/// ground at the end (normal forces > 0).
std::vector<double> drive(PhysicsPlantConfig config, CollisionDetection collision) {
  config.physics.collision = collision;
  PhysicsPlant plant(config);
  for (int k = 0; k < 3000; ++k) {
    const double t = plant.time();
    plant.set_wheel_speed_setpoints({8.0 + 4.0 * std::sin(t), 8.0 - 3.0 * std::cos(2.0 * t)});
    plant.step();
  }
  EXPECT_GT(plant.state().normal_force_l, 1.0) << "the left wheel should carry load";
  EXPECT_GT(std::hypot(plant.state().pose.x, plant.state().pose.y), 0.5) << "it should move";
  return state_fields(plant.state());
}

void expect_same_physics(const PhysicsPlantConfig& config) {
  const std::vector<double> direct = drive(config, CollisionDetection::kDirect);
  const std::vector<double> bullet = drive(config, CollisionDetection::kBullet);
  ASSERT_EQ(direct.size(), bullet.size());
  for (std::size_t i = 0; i < direct.size(); ++i) {
    EXPECT_EQ(std::memcmp(&direct[i], &bullet[i], sizeof(double)), 0)
        << "field " << i << ": direct " << direct[i] << ", Bullet " << bullet[i];
  }
}

// Bitwise: the direct path makes the same manifold points in the same manifolds, in the
// same order, through Bullet's own btManifoldResult, so the solver sees the same rows.
TEST(RobotGroundCollision, FlatGroundWithFrictionPatchesGivesBulletsPhysicsToTheBit) {
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.6);
  config.physics.friction_patches = {{0.5, 1.5, -2.0, 2.0, 0.2}};
  config.initial_pose = {0.3, -0.2, 0.7};
  expect_same_physics(config);
}

TEST(RobotGroundCollision, ASlopeGivesBulletsPhysicsToTheBit) {
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.terrain.type = TerrainConfig::Type::kSlope;
  config.physics.terrain.angle = 0.1;
  config.physics.terrain.uphill = 0.4;
  expect_same_physics(config);
}

TEST(RobotGroundCollision, AHeightfieldGivesBulletsPhysicsToTheBit) {
  // Bumps of 2 cm on a 5 m square: the wheels' contacts are with the heightfield's
  // triangles (each sphere's through Bullet's sphere-triangle detector, run without the
  // broadphase and the compound algorithm).
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.terrain = physics_test::cosine_bumps(101, 0.01);
  expect_same_physics(config);
}

TEST(RobotGroundCollision, AnObstacleDrivenOverGivesBulletsPhysicsToTheBit) {
  // A 1 cm plate ahead: the wheels climb onto it (boxes: Bullet's compound algorithm).
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  ObstacleConfig plate;
  plate.size = {1.0, 3.0, 0.01};
  plate.position = {0.8, 0.0, 0.005};
  config.physics.obstacles = {plate};
  expect_same_physics(config);
}

// The direct path is the one taken: Bullet's broadphase pairs the colliders as they are
// added, but no pair of its cache gets a collision algorithm, where the generic pipeline
// gives one to each pair it processes.
TEST(RobotGroundCollision, TheDirectPathRunsNoneOfBulletsPairAlgorithms) {
  for (const CollisionDetection collision :
       {CollisionDetection::kDirect, CollisionDetection::kBullet}) {
    PhysicsConfig physics;
    physics.collision = collision;
    GroundWorld world(physics);
    const UrdfMultibody robot(physics_test::paper_robot(), std::nullopt,
                              btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.2)),
                              MultibodyBuildOptions{}, world.world());
    ASSERT_TRUE(RobotGroundCollision::covers(world.world()));
    for (int k = 0; k < 200; ++k) world.step();
    btOverlappingPairCache* cache = world.world().getPairCache();
    int processed = 0;
    for (int p = 0; p < cache->getNumOverlappingPairs(); ++p) {
      if (cache->getOverlappingPairArrayPtr()[p].m_algorithm != nullptr) ++processed;
    }
    if (collision == CollisionDetection::kDirect) {
      EXPECT_EQ(processed, 0);
    } else {
      EXPECT_GE(processed, 3);  // at least the two wheels and the caster with the plane
    }
    int points = 0;
    btDispatcher* dispatcher = world.world().getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      points += dispatcher->getManifoldByIndexInternal(m)->getNumContacts();
    }
    EXPECT_GE(points, 3) << "dropped 0.2 m, the robot rests on its wheels and caster";
  }
}

}  // namespace
}  // namespace wmr
