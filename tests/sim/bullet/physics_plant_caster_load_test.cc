// Tests fixed casters on their sprung mounts: a caster a fraction of a millimetre off the
// wheels' ground leaves the wheels their load and the robot drives; casters millimetres low
// still carry the robot, and the warning after settling gives the load split and the
// casters' heights, and the reason of the run that then fails says so.

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "sim/bullet/caster_mount.h"
#include "sim/bullet/physics_plant.h"
#include "sim/execution/run_execution.h"
#include "sim/io/warning.h"
#include "sim/robot/robot_model.h"
#include "sim/scenario/scenario_loader.h"
#include "tests/sim/bullet/physics_test_support.h"
#include "tests/support/warning_capture.h"

namespace wmr {
namespace {

const std::string kFourCasters =
    WMRSIM_SOURCE_DIR "/tests/data/robots/casters/four_caster_bot.urdf.xacro";
constexpr double kMass = 39.0;  // [kg]: chassis 35, wheels 2 x 1.5, casters 4 x 0.25

using wmr::testing::WarningCapture;

/// The four-caster robot with its casters `drop` [m] below the wheels' ground.
RobotModel four_caster_bot(const std::string& drop) {
  RobotLoadOptions options;
  options.xacro_args = {{"caster_drop", drop}};
  return load_robot_model(kFourCasters, options);
}

PhysicsPlantConfig on_flat_ground(RobotModel robot) {
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.8);
  config.robot = std::move(robot);
  return config;
}

// Casters 12 mm below the wheels' ground, far more than their mounts give under the robot
// (the wheels keep half their rigid share down to h = (5/6) W / (4 k) = 3.75 mm): the chassis
// rests on its four casters (each mount takes W / 4 less its caster's weight, 93.2 N, at
// q = 4.4 mm on k = (W / 6) / 3 mm = 21.3 kN/m), the wheels hang 7.6 mm above the ground
// and carry nothing of the 382.6 N. A rigid chassis on six evenly stiff supports (the
// wheels counted under their hubs) would load each with W / 6 by symmetry (COM over the
// axle centre), W / 3 = 127.5 N on the two wheels.
TEST(PhysicsPlantCasterLoad, CastersMillimetresLowAreWarnedAboutWithTheLoadSplit) {
  WarningCapture warnings;
  const PhysicsPlant plant(on_flat_ground(four_caster_bot("0.012")));
  ASSERT_EQ(warnings.lines.size(), 1u);
  const std::string number = "([-0-9.e]+)";
  const std::regex expected(
      kFourCasters + ": the casters carry the robot: after settling the drive wheels carry " +
      number + " N, 'front_left_caster' " + number + " N, 'front_right_caster' " + number +
      " N, 'rear_left_caster' " + number + " N, 'rear_right_caster' " + number +
      " N \\(a rigid chassis would put " + number +
      " N on the drive wheels\\); the casters' lowest points lie 'front_left_caster' 12 mm "
      "below, 'front_right_caster' 12 mm below, 'rear_left_caster' 12 mm below, "
      "'rear_right_caster' 12 mm below the drive wheels' ground");
  std::smatch match;
  ASSERT_TRUE(std::regex_match(warnings.lines[0], match, expected)) << warnings.lines[0];
  const double weight = kMass * physics_test::kGravity;
  EXPECT_LT(std::stod(match[1]), 0.01 * weight);  // the wheels: nothing
  double casters = 0.0;
  for (std::size_t k = 2; k <= 5; ++k) casters += std::stod(match[k]);
  EXPECT_NEAR(casters, weight, 0.01 * weight);
  EXPECT_NEAR(std::stod(match[6]), weight / 3.0, 0.02 * weight);
  // The plant's failure hint is the warning's text.
  EXPECT_EQ(kFourCasters + ": " + plant.failure_hint(), warnings.lines[0]);
}

// Casters 0.1 mm below the wheels' ground, as a published robot had them. On rigid casters
// the wheels carried nothing; on their mounts (k = (W / 6) / 3 mm = 21.3 kN/m each, the
// weight W = 382.6 N shared by six supports) each caster, pushed up 0.1 mm by the level
// chassis on its rigid wheels, carries k 0.1 mm = 2.13 N of the chassis and its own
// 0.25 kg, 2.45 N: 4.58 N, 18.3 N the four; the wheels the rest, 364.3 N, far over the 80 %
// of the rigid chassis's W / 3 = 127.5 N they need for traction. No warning.
TEST(PhysicsPlantCasterLoad, CastersATenthOfAMillimetreLowLeaveTheWheelsTheirLoad) {
  WarningCapture warnings;
  const PhysicsPlant plant(on_flat_ground(four_caster_bot("0.0001")));
  EXPECT_EQ(warnings.lines, std::vector<std::string>{});
  EXPECT_EQ(plant.failure_hint(), "");
  const double weight = kMass * physics_test::kGravity;
  const double caster =
      weight / 6.0 / kCasterMountDeflection * 1e-4 + 0.25 * physics_test::kGravity;
  const PlantState& s = plant.state();
  RecordProperty("wheels_N", std::to_string(s.normal_force_l + s.normal_force_r));
  RecordProperty("casters_N", std::to_string(s.normal_force_caster));
  EXPECT_GT(s.normal_force_l + s.normal_force_r, 0.8 * weight / 3.0);
  EXPECT_NEAR(s.normal_force_l + s.normal_force_r, weight - 4.0 * caster, 0.01 * weight);
  EXPECT_NEAR(s.normal_force_l, s.normal_force_r, 0.01 * weight);
  // The readout's caster force sums the four mounts' loads.
  EXPECT_NEAR(s.normal_force_caster, 4.0 * caster, 0.01 * weight);
}

// Casters 1 mm or 0.3 mm above the wheels' ground: the robot stands on its wheels (it
// rocks onto one pair of casters, its COM over the axle), and the shipped paper robot
// stands on its wheels and its swivel caster: no warning, no hint.
TEST(PhysicsPlantCasterLoad, RobotsOnTheirWheelsAreNotWarnedAbout) {
  WarningCapture warnings;
  const PhysicsPlant raised(on_flat_ground(four_caster_bot("-0.001")));
  EXPECT_EQ(raised.failure_hint(), "");
  const PhysicsPlant slightly_raised(on_flat_ground(four_caster_bot("-0.0003")));
  EXPECT_EQ(slightly_raised.failure_hint(), "");
  const PhysicsPlant paper(physics_test::paper_plant_config());
  EXPECT_EQ(paper.failure_hint(), "");
  EXPECT_EQ(warnings.lines, std::vector<std::string>{});
}

/// The paper circle (1 m radius at 1 m/s, odometry feedback) driven by the four-caster
/// robot with its casters `drop` [m] below the wheels' ground, for `duration` [s]: from the
/// scenario's start at rest 0.5 m outside the circle, or `on_circle` at its start and speed.
RunOutcome drive_paper_circle(const std::string& drop, double duration, bool on_circle = false) {
  Scenario scenario = load_scenario(WMRSIM_SOURCE_DIR "/scenarios/paper_circle.yaml");
  scenario.robot = four_caster_bot(drop);
  scenario.duration = duration;
  if (on_circle) {
    scenario.initial_pose = {0.0, 0.0, 0.0};
    scenario.initial_velocity = {1.0, 1.0};
  }
  return execute_run(scenario, {});
}

// The paper circle driven by the robot standing on its casters 12 mm low: its wheels cannot
// drive it, the run fails, and its reason says why.
TEST(PhysicsPlantCasterLoad, AFailedRunSaysTheCastersCarryTheRobot) {
  WarningCapture warnings;
  const RunOutcome outcome = drive_paper_circle("0.012", 5.0);
  EXPECT_EQ(outcome.result.status, RunStatus::kDiverged);
  EXPECT_NE(outcome.result.reason.find("; the casters carry the robot: after settling the drive "
                                       "wheels carry "),
            std::string::npos)
      << outcome.result.reason;
}

// Casters 0.1 mm low, where rigid casters diverged ("both drive wheels off the ground"),
// or 0.3 mm high: started on the circle at its speed, the wheels carry the robot and it
// drives the paper circle to its end within the scenario's own expectations (the paper
// robot's: RMS error under 0.25 m, final error under 2 cm, odometry drift under 1 cm, no
// skid).
TEST(PhysicsPlantCasterLoad, CastersAFractionOfAMillimetreOffDriveThePaperCircle) {
  for (const std::string drop : {"0.0001", "-0.0003"}) {
    WarningCapture warnings;
    const RunOutcome outcome = drive_paper_circle(drop, 20.0, /*on_circle=*/true);
    EXPECT_EQ(outcome.result.status, RunStatus::kOk) << drop << ": " << outcome.result.reason;
    for (const ExpectationResult& check : outcome.checks) {
      EXPECT_TRUE(check.passed) << drop << ": " << check.metric << " " << check.value;
    }
    EXPECT_EQ(warnings.lines, std::vector<std::string>{}) << drop;
  }
}

// From the scenario's start, at rest 0.5 m outside the circle, the robot drives the circle
// to its end too (not diverged, no warning), but its launch spins the wheels whatever its
// casters: accelerating at the motors' current limit (2 x 10.5 N m on r = 0.1 m: 210 N)
// with its COM h = 0.15 m up moves m a h / L = 210 * 0.15 / 0.2 = 157 N onto the rear
// casters, leaving the wheels 225 N, mu N = 203 N < 210 N; the heading slips 0.24 rad that
// odometry does not see, and the paper robot's 1 cm odometry bound is not this robot's.
TEST(PhysicsPlantCasterLoad, ALaunchFromRestDrivesThePaperCircleToItsEnd) {
  for (const std::string drop : {"0.0001", "-0.0003"}) {
    WarningCapture warnings;
    const RunOutcome outcome = drive_paper_circle(drop, 20.0);
    EXPECT_NE(outcome.result.status, RunStatus::kDiverged) << drop << ": " << outcome.result.reason;
    EXPECT_EQ(warnings.lines, std::vector<std::string>{}) << drop;
  }
}

}  // namespace
}  // namespace wmr
