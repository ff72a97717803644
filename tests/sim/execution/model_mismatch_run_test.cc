// Tests runs whose simulated robot differs from its URDF (uncertainty:): the odometry
// drift a wheel-radius error makes on a line, a track error on a turn, and the mass.
#include <gtest/gtest.h>

#include "sim/execution/plant_factory.h"
#include "sim/execution/run_execution.h"
#include "sim/io/input_error.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios";

Pose2 true_and_odometry(const Scenario& scenario, Pose2* odometry) {
  std::unique_ptr<Simulation> simulation = make_simulation(scenario);
  simulation->start({}, nullptr);
  while (simulation->advance()) {
  }
  simulation->finish();
  *odometry = simulation->odometry_pose();
  return simulation->state().pose;
}

TEST(ModelMismatchRun, ALargerTrueWheelPutsTheTruthAheadOfTheOdometry) {
  // Both true wheels 2 % larger: each encoder count is 2 % more ground than the nominal
  // r says, so x_true / x_odometry = 1.02 on a line (the controller tracks the odometry,
  // which reaches 5 m). Tolerance 1e-3: slip and the encoders' 2000 counts per turn.
  Scenario scenario = load_scenario(kScenarios / "wheel_radius_mismatch.yaml");
  Pose2 odometry;
  const Pose2 truth = true_and_odometry(scenario, &odometry);
  EXPECT_NEAR(truth.x / odometry.x, 1.02, 1e-3);
  EXPECT_NEAR(odometry.x, 5.0, 0.01);

  scenario.uncertainty.wheel_radius_scale = {1.0, 1.0};
  const Pose2 nominal = true_and_odometry(scenario, &odometry);
  EXPECT_NEAR(nominal.x / odometry.x, 1.0, 1e-3);
}

TEST(ModelMismatchRun, OneLargerWheelMakesTheOdometryVeer) {
  // Right wheel 1 % larger: driving "straight" by the encoders, the true robot turns left
  // at w = v (r_R - r_L) / (r b) = 0.5 * 0.01 / 0.504 = 0.0099 rad/s, while the odometry's
  // heading stays on the line; over 10 s the true heading is 0.099 rad off the odometry's.
  Scenario scenario = load_scenario(kScenarios / "wheel_radius_mismatch.yaml");
  scenario.uncertainty.wheel_radius_scale = {1.0, 1.01};
  Pose2 odometry;
  const Pose2 truth = true_and_odometry(scenario, &odometry);
  EXPECT_NEAR(truth.theta - odometry.theta, 0.0099 * 10.0, 0.01);
}

TEST(ModelMismatchRun, MassAndTrackScaleTheBuiltRobot) {
  Scenario scenario = load_scenario(kScenarios / "wheel_radius_mismatch.yaml");
  scenario.uncertainty = {{1.0, 1.0}, 1.1, 1.25};
  PhysicsPlant plant(physics_plant_config(scenario));
  // The paper robot's 34 kg, every link scaled by 1.25.
  EXPECT_NEAR(plant.robot().total_mass(), 1.25 * 34.0, 1e-9);
  // The drive joints 1.1 times as far from the axle centre: b = 1.1 * 0.504 m.
  double left = 0.0, right = 0.0;
  for (const DriveWheelLink& wheel : plant.robot().drive_wheels()) {
    (wheel.left ? left : right) = plant.robot().joint_pivot_in_base(wheel.link).y();
  }
  EXPECT_NEAR(left - right, 1.1 * 0.504, 1e-9);
}

TEST(ModelMismatchRun, IsBadInputInKinematicMode) {
  ScenarioLoadOptions options;
  options.mode_override = PlantMode::kKinematic;
  try {
    load_scenario(kScenarios / "wheel_radius_mismatch.yaml", options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("uncertainty: applies to the physics model only"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wmr
