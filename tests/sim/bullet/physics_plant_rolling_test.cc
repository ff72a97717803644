// Tests that the physics robot rolls without slip or side-slip under the wheel-speed driver on high
// friction.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controller/differential_drive.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

struct RollingMeasures {
  double max_abs_slip;   // [-], both wheels
  double max_abs_v_lat;  // [m/s]
  double mean_v;         // [m/s]
  double mean_w;         // [rad/s]
};

// Holds the wheel-speed set-points of (v, w), lets the driver settle for 2 s (its closed
// loop time constant is ~0.02 s, the robot's start-up a few tenths), then measures 3 s.
RollingMeasures roll(const BodyVelocity& command, WheelContactModel model) {
  MultibodyBuildOptions options;
  options.wheel_contact = model;
  PhysicsPlant plant(physics_test::paper_plant_config(0.9), options);
  const DifferentialDrive drive(0.085, 0.504);
  plant.set_wheel_speed_setpoints(drive.wheel_speeds(command));
  physics_test::run_for(plant, 2.0);
  RollingMeasures m{0.0, 0.0, 0.0, 0.0};
  const int samples = 3000;
  for (int i = 0; i < samples; ++i) {
    plant.step();
    const PlantState& s = plant.state();
    m.max_abs_slip = std::max({m.max_abs_slip, std::abs(s.slip_l), std::abs(s.slip_r)});
    m.max_abs_v_lat = std::max(m.max_abs_v_lat, std::abs(s.v_lat));
    m.mean_v += s.v / samples;
    m.mean_w += s.w / samples;
  }
  return m;
}

// mu = 0.9 against a rolling-resistance-free robot: the wheels need only the motor
// friction torque (~0.15 N m, 1.7 N at the contact against 0.9 * 94 N available), so the
// friction constraint holds and the ground truth should be the kinematic model's.
TEST(PhysicsRollingTest, StraightAtPaperSpeedHasNoSlip) {
  const RollingMeasures m = roll({0.4, 0.0}, MultibodyBuildOptions{}.wheel_contact);
  RecordProperty("max_abs_slip", std::to_string(m.max_abs_slip));
  RecordProperty("max_abs_v_lat", std::to_string(m.max_abs_v_lat));
  EXPECT_LT(m.max_abs_slip, 0.01);
  EXPECT_LT(m.max_abs_v_lat, 0.01);
  EXPECT_NEAR(m.mean_v, 0.4, 0.004);  // the driver holds the set-point within 1 %
  EXPECT_NEAR(m.mean_w, 0.0, 1e-3);
}

// The paper's line scenario starts at 0.4 m/s and 0.3 rad/s: lateral acceleration
// 0.12 m/s^2, 4 % of what mu = 0.9 carries, so still no slip.
TEST(PhysicsRollingTest, GentleTurnHasNoSlip) {
  const RollingMeasures m = roll({0.4, 0.3}, MultibodyBuildOptions{}.wheel_contact);
  RecordProperty("max_abs_slip", std::to_string(m.max_abs_slip));
  RecordProperty("max_abs_v_lat", std::to_string(m.max_abs_v_lat));
  EXPECT_LT(m.max_abs_slip, 0.01);
  EXPECT_LT(m.max_abs_v_lat, 0.01);
  EXPECT_NEAR(m.mean_v, 0.4, 0.004);
  EXPECT_NEAR(m.mean_w, 0.3, 0.003);
}

// A cylinder touches at a rim 0.02 m (half its width) off the wheel mid-plane; in a turn
// of wheel path radius R_w that rim's path differs by 0.02 / R_w, which shows as a
// steady slip ratio (here R_w = 1.333 -/+ 0.252 m: about 1.8 % and 1.3 %). This is the
// measured reason the sphere is the default; the check pins the explanation.
TEST(PhysicsRollingTest, SoftCylinderScrubsInTurnsAsItsTreadWidthPredicts) {
  const RollingMeasures m = roll({0.4, 0.3}, WheelContactModel::kSoftCylinder);
  RecordProperty("max_abs_slip", std::to_string(m.max_abs_slip));
  const double inner_path_radius = 0.4 / 0.3 - 0.252;  // [m]
  EXPECT_GT(m.max_abs_slip, 0.5 * 0.02 / inner_path_radius);
}

}  // namespace
}  // namespace wmr
