// Tests that equal drive-wheel torques drive the physics robot straight, per wheel contact model.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

struct Drift {
  double heading_deg;  // heading change after 5 m [deg]
  double lateral_m;    // sideways offset after 5 m [m]
};

// Equal torques of 0.5 N m from rest: the robot accelerates at about
// 2 tau / r / (m + 2 I_w / r^2) = 11.8 N / 56.1 kg = 0.21 m/s^2 and covers 5 m in about
// 7 s, far below the traction limit (0.9 * 94 N per wheel against 5.9 N needed), so a
// symmetric robot has no reason to turn: any heading change is a contact artefact.
Drift drift_over_five_metres(WheelContactModel model) {
  MultibodyBuildOptions options;
  options.wheel_contact = model;
  PhysicsPlant plant(physics_test::paper_plant_config(0.9), options);
  plant.set_joint_torques(0.5, 0.5);
  while (plant.state().pose.x < 5.0 && plant.time() < 20.0) plant.step();
  EXPECT_GE(plant.state().pose.x, 5.0) << "did not reach 5 m in 20 s";
  return {plant.state().pose.theta * 180.0 / std::numbers::pi, plant.state().pose.y};
}

TEST(PhysicsStraightLineTest, EqualTorquesDriveStraightWithTheDefaultSphereWheels) {
  const Drift drift = drift_over_five_metres(MultibodyBuildOptions{}.wheel_contact);
  RecordProperty("heading_drift_deg", std::to_string(drift.heading_deg));
  EXPECT_LT(std::abs(drift.heading_deg), 0.5);
  EXPECT_LT(std::abs(drift.lateral_m), 0.02);
}

TEST(PhysicsStraightLineTest, SoftCylinderWheelsAlsoDriveStraight) {
  const Drift drift = drift_over_five_metres(WheelContactModel::kSoftCylinder);
  RecordProperty("heading_drift_deg", std::to_string(drift.heading_deg));
  EXPECT_LT(std::abs(drift.heading_deg), 0.5);
}

// A rigid cylinder's contact flips between its rims and veers. Measured here
// (not asserted: it documents why the model is not used).
TEST(PhysicsStraightLineTest, MeasuresTheRigidCylinderVeer) {
  const Drift drift = drift_over_five_metres(WheelContactModel::kRigidCylinder);
  RecordProperty("heading_drift_deg", std::to_string(drift.heading_deg));
  std::printf("rigid cylinder: heading drift %.3f deg, lateral %.3f m over 5 m\n",
              drift.heading_deg, drift.lateral_m);
}

}  // namespace
}  // namespace wmr
