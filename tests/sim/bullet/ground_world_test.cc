// Tests that ground friction patches change the friction the physics robot meets.

#include "sim/bullet/ground_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

using physics_test::kGravity;

TEST(PhysicsFrictionPatchTest, LaterPatchesWinAndBoundsAreInside) {
  PhysicsConfig physics;
  physics.ground_friction = 0.8;
  physics.friction_patches = {{0.0, 2.0, -1.0, 1.0, 0.1}, {1.0, 3.0, -1.0, 1.0, 0.3}};
  EXPECT_DOUBLE_EQ(ground_friction_at(physics, -0.5, 0.0), 0.8);
  EXPECT_DOUBLE_EQ(ground_friction_at(physics, 0.0, 1.0), 0.1);  // on the bound
  EXPECT_DOUBLE_EQ(ground_friction_at(physics, 1.5, 0.0), 0.3);  // overlap: the later one
  EXPECT_DOUBLE_EQ(ground_friction_at(physics, 3.5, 0.0), 0.8);
}

// Constant torques of 3 N m per wheel from rest. On mu = 0.9 that needs
// F = 2 tau (1 - I_w / J) / r ~ 43 N of 168 N available: no slip, acceleration
// 2 tau / (r (m + 2 I_w / r^2)) = 70.6 / 56.1 = 1.26 m/s^2. On a mu = 0.05 patch the drive
// wheels carry N_d = m g (1 - d / x_c) = 188 N and can push with at most mu N_d = 9.4 N:
// the wheels spin up and the robot accelerates at no more than mu N_d / m = 0.28 m/s^2
// (slightly more: accelerating moves m a h / x_c ~ 5 N, 3 %, onto the drive wheels;
// measured +11 %, inside the 15 % bound).
TEST(PhysicsFrictionPatchTest, WheelsSpinAndAccelerationDropsOnALowFrictionPatch) {
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.friction_patches = {{1.0, 50.0, -5.0, 5.0, 0.05}};
  PhysicsPlant plant(config);
  plant.set_joint_torques(3.0, 3.0);

  // Before the patch: grip.
  while (plant.state().pose.x < 0.5) {
    plant.step();
    ASSERT_LT(plant.time(), 5.0);
  }
  const double v_before = plant.state().v;
  const double t_before = plant.time();
  while (plant.state().pose.x < 0.8) plant.step();
  const double grip_acceleration = (plant.state().v - v_before) / (plant.time() - t_before);
  EXPECT_LT(std::abs(plant.state().slip_l), 0.01);
  EXPECT_NEAR(grip_acceleration, 70.6 / 56.1, 0.05 * 70.6 / 56.1);

  // On the patch (the caster reaches it first at x_axle = 0.68 m, the drive wheels at 1 m;
  // measure once everything is on it).
  while (plant.state().pose.x < 1.2) plant.step();
  const double v_on = plant.state().v;
  const double t_on = plant.time();
  physics_test::run_for(plant, 1.0);
  const PlantState& s = plant.state();
  const double patch_acceleration = (s.v - v_on) / (plant.time() - t_on);
  const double limit = 0.05 * kGravity * (1.0 - 0.14 / 0.32);
  RecordProperty("grip_acceleration", std::to_string(grip_acceleration));
  RecordProperty("patch_acceleration", std::to_string(patch_acceleration));
  RecordProperty("patch_slip", std::to_string(s.slip_l));
  EXPECT_GT(s.slip_l, 0.5);
  EXPECT_GT(s.slip_r, 0.5);
  EXPECT_NEAR(patch_acceleration, limit, 0.15 * limit);
}

}  // namespace
}  // namespace wmr
