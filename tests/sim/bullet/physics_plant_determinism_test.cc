// Tests that the physics plant is deterministic: the same inputs give bit-identical states.

#include <gtest/gtest.h>

#include <cstring>

#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

PlantState run(const PhysicsPlantConfig& config) {
  PhysicsPlant plant(config);
  for (int k = 0; k < 3000; ++k) {
    const double t = plant.time();
    plant.set_wheel_speed_setpoints({8.0 + 4.0 * std::sin(t), 8.0 - 3.0 * std::cos(2.0 * t)});
    plant.step();
  }
  return plant.state();
}

TEST(PhysicsDeterminismTest, SameInputsGiveBitIdenticalStates) {
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.6);
  config.physics.friction_patches = {{0.5, 1.5, -2.0, 2.0, 0.2}};
  config.initial_pose = {0.3, -0.2, 0.7};
  config.initial_velocity = {0.4, 0.3};
  const PlantState a = run(config);
  const PlantState b = run(config);
  // Field by field, exactly: a fresh world per plant and fixed insertion order.
  const double fields_a[] = {a.pose.x,
                             a.pose.y,
                             a.pose.theta,
                             a.v,
                             a.w,
                             a.v_lat,
                             a.wheel_angle_l,
                             a.wheel_angle_r,
                             a.normal_force_l,
                             a.normal_force_caster,
                             a.motor_current_r,
                             a.tilt};
  const double fields_b[] = {b.pose.x,
                             b.pose.y,
                             b.pose.theta,
                             b.v,
                             b.w,
                             b.v_lat,
                             b.wheel_angle_l,
                             b.wheel_angle_r,
                             b.normal_force_l,
                             b.normal_force_caster,
                             b.motor_current_r,
                             b.tilt};
  EXPECT_EQ(std::memcmp(fields_a, fields_b, sizeof(fields_a)), 0);
  EXPECT_GT(a.pose.x * a.pose.x + a.pose.y * a.pose.y, 0.5) << "the robot should have moved";
}

}  // namespace
}  // namespace wmr
