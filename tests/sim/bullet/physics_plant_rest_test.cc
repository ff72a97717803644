// Tests the physics plant at rest: ground normal forces carry the weight and split as the lever
// rule says.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

using physics_test::kGravity;

// Paper robot (URDF header and paper section 3): m = 34 kg, COM d = 0.14 m ahead of the
// axle. The caster contact is the swivel axis (0.35 m ahead of the axle) less the 0.03 m
// trail of the caster wheel: x_c = 0.32 m. Three supports on a line-symmetric robot are
// statically determinate: moments about the axle give N_c x_c = m g d, so
//   N_c = m g d / x_c = 145.9 N,  N_l = N_r = (m g - N_c) / 2 = 93.8 N.
constexpr double kMass = 34.0;           // [kg]
constexpr double kComAhead = 0.14;       // [m]
constexpr double kCasterContact = 0.32;  // [m]

TEST(PhysicsRestTest, NormalForcesCarryTheWeightAndFollowTheLeverRule) {
  PhysicsPlant plant(physics_test::paper_plant_config());
  plant.set_joint_torques(0.0, 0.0);
  // Average over the second half of 1 s so the initial settling is excluded.
  physics_test::run_for(plant, 0.5);
  double sum_l = 0.0, sum_r = 0.0, sum_c = 0.0;
  const int samples = 500;
  for (int i = 0; i < samples; ++i) {
    plant.step();
    sum_l += plant.state().normal_force_l;
    sum_r += plant.state().normal_force_r;
    sum_c += plant.state().normal_force_caster;
  }
  const double n_l = sum_l / samples, n_r = sum_r / samples, n_c = sum_c / samples;
  const double weight = kMass * kGravity;
  const double expected_caster = weight * kComAhead / kCasterContact;
  const double expected_wheel = 0.5 * (weight - expected_caster);
  RecordProperty("normal_left_N", std::to_string(n_l));
  RecordProperty("normal_right_N", std::to_string(n_r));
  RecordProperty("normal_caster_N", std::to_string(n_c));

  EXPECT_NEAR(n_l + n_r + n_c, weight, 0.01 * weight);
  EXPECT_NEAR(n_c, expected_caster, 0.05 * expected_caster);
  EXPECT_NEAR(n_l, expected_wheel, 0.05 * expected_wheel);
  EXPECT_NEAR(n_r, expected_wheel, 0.05 * expected_wheel);
  EXPECT_TRUE(plant.state().contact_l);
  EXPECT_TRUE(plant.state().contact_r);
  // At rest the robot neither creeps nor turns (1 mm, 0.01 deg: far above round-off,
  // far below anything the tracking metrics could see).
  EXPECT_NEAR(plant.state().pose.x, 0.0, 1e-3);
  EXPECT_NEAR(plant.state().pose.y, 0.0, 1e-3);
  EXPECT_NEAR(plant.state().pose.theta, 0.0, 1e-2 * std::numbers::pi / 180.0);
  EXPECT_LT(plant.state().tilt, 1e-3);
}

TEST(PhysicsRestTest, PayloadAddsItsWeightToTheSupports) {
  // A 10 kg payload on the axle line (x = 0) adds its whole weight to the drive wheels
  // (moment arm 0 about the axle) and nothing to the caster.
  PhysicsPlantConfig config = physics_test::paper_plant_config();
  config.payload = PayloadConfig{10.0, {0.0, 0.0, 0.2}, {0.1, 0.1, 0.1}};
  PhysicsPlant plant(config);
  plant.set_joint_torques(0.0, 0.0);
  physics_test::run_for(plant, 1.0);
  const PlantState& s = plant.state();
  const double weight = (kMass + 10.0) * kGravity;
  const double expected_caster = kMass * kGravity * kComAhead / kCasterContact;
  EXPECT_NEAR(s.normal_force_l + s.normal_force_r + s.normal_force_caster, weight, 0.01 * weight);
  EXPECT_NEAR(s.normal_force_caster, expected_caster, 0.05 * expected_caster);
}

}  // namespace
}  // namespace wmr
