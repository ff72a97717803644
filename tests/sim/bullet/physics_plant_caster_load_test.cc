// Tests what a robot whose casters carry it is told: the warning after settling with the
// load split and the casters' heights, and the reason of the run that then fails.

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "sim/bullet/physics_plant.h"
#include "sim/execution/run_execution.h"
#include "sim/io/warning.h"
#include "sim/robot/robot_model.h"
#include "sim/scenario/scenario_loader.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

const std::string kFourCasters =
    WMRSIM_SOURCE_DIR "/tests/data/robots/casters/four_caster_bot.urdf.xacro";
constexpr double kMass = 39.0;  // [kg]: chassis 35, wheels 2 x 1.5, casters 4 x 0.25

/// Collects the warnings given while it lives.
class WarningCapture {
 public:
  WarningCapture()
      : previous_(set_warning_handler([this](const std::string& text) { lines.push_back(text); })) {
  }
  ~WarningCapture() { set_warning_handler(previous_); }
  std::vector<std::string> lines;

 private:
  WarningHandler previous_;
};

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

// Rigid casters 0.1 mm below rigid wheels: the chassis rests on its four casters and the
// wheels hang 0.1 mm above the ground, carrying nothing of the 382.6 N. A rigid chassis on
// six evenly stiff supports would load each with W / 6 by symmetry (COM over the axle
// centre), W / 3 = 127.5 N on the two wheels.
TEST(PhysicsPlantCasterLoad, CastersBelowTheWheelsAreWarnedAboutWithTheLoadSplit) {
  WarningCapture warnings;
  const PhysicsPlant plant(on_flat_ground(four_caster_bot("0.0001")));
  ASSERT_EQ(warnings.lines.size(), 1u);
  const std::string number = "([-0-9.e]+)";
  const std::regex expected(
      kFourCasters + ": the casters carry the robot: after settling the drive wheels carry " +
      number + " N, 'front_left_caster' " + number + " N, 'front_right_caster' " + number +
      " N, 'rear_left_caster' " + number + " N, 'rear_right_caster' " + number +
      " N \\(a rigid chassis would put " + number +
      " N on the drive wheels\\); the casters' lowest points lie 'front_left_caster' 0.1 mm "
      "below, 'front_right_caster' 0.1 mm below, 'rear_left_caster' 0.1 mm below, "
      "'rear_right_caster' 0.1 mm below the drive wheels' ground");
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

// Casters 1 mm above the wheels' ground: the robot stands on its wheels (it rocks onto one
// pair of casters, its COM over the axle), and the shipped paper robot stands on its wheels
// and its swivel caster: no warning, no hint.
TEST(PhysicsPlantCasterLoad, RobotsOnTheirWheelsAreNotWarnedAbout) {
  WarningCapture warnings;
  const PhysicsPlant raised(on_flat_ground(four_caster_bot("-0.001")));
  EXPECT_EQ(raised.failure_hint(), "");
  const PhysicsPlant paper(physics_test::paper_plant_config());
  EXPECT_EQ(paper.failure_hint(), "");
  EXPECT_EQ(warnings.lines, std::vector<std::string>{});
}

// The paper circle driven by the robot on its casters: its wheels cannot drive it, the run
// fails, and its reason says why.
TEST(PhysicsPlantCasterLoad, AFailedRunSaysTheCastersCarryTheRobot) {
  WarningCapture warnings;
  Scenario scenario = load_scenario(WMRSIM_SOURCE_DIR "/scenarios/paper_circle.yaml");
  scenario.robot = four_caster_bot("0.0001");
  scenario.duration = 5.0;
  const RunOutcome outcome = execute_run(scenario, {});
  EXPECT_EQ(outcome.result.status, RunStatus::kDiverged);
  EXPECT_NE(outcome.result.reason.find("; the casters carry the robot: after settling the drive "
                                       "wheels carry "),
            std::string::npos)
      << outcome.result.reason;
}

}  // namespace
}  // namespace wmr
