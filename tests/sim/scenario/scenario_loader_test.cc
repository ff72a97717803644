// Tests scenario loading: a valid file loads into the structs, and every defect class
// gives its whole one-line message "FILE:LINE:COL: key.path: what (got X)".
#include "sim/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/robot/robot_model_cache.h"
#include "sim/scenario/schema.h"
#include "tests/support/registered_names.h"
#include "tests/support/warning_capture.h"

namespace wmr {
namespace {

const std::string kRobot =
    (std::filesystem::path(WMRSIM_SOURCE_DIR) / "robots/paper_wmr/paper_wmr.urdf").string();

// A valid scenario, one key per line so that tests can replace a line by number.
std::vector<std::string> base_lines() {
  return {
      "name: t",                                                            // 1
      "robot: " + kRobot,                                                   // 2
      "mode: kinematic",                                                    // 3
      "duration: 5.0",                                                      // 4
      "physics:",                                                           // 5
      "  dt: 0.001",                                                        // 6
      "trajectory: {type: circle, speed: 1.0, angular_speed: 1.0}",         // 7
      "initial_pose: [0.0, -0.5, 0.0]",                                     // 8
      "controller:",                                                        // 9
      "  type: improved_smc",                                               // 10
      "  period: 0.1",                                                      // 11
      "  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}",  // 12
  };
}

class ScenarioLoader : public ::testing::Test {
 protected:
  const std::filesystem::path file_ = "s.yaml";

  static std::string text(std::vector<std::string> lines) {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
  }
  // The base scenario with line `number` (1-based) replaced by `replacement`.
  static std::string with_line(int number, const std::string& replacement) {
    auto lines = base_lines();
    lines[static_cast<std::size_t>(number - 1)] = replacement;
    return text(lines);
  }
  static std::string with_extra(const std::string& extra) {
    auto lines = base_lines();
    lines.push_back(extra);
    return text(lines);
  }
  std::string error_of(const std::string& yaml) {
    try {
      parse_scenario(yaml, file_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(ScenarioLoader, LoadsTheBaseScenario) {
  const Scenario s = parse_scenario(text(base_lines()), file_);
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.mode, PlantMode::kKinematic);
  EXPECT_EQ(s.physics.dt, 0.001);
  EXPECT_EQ(s.trajectory.type, "circle");
  EXPECT_EQ(s.initial_pose.y, -0.5);
  EXPECT_EQ(s.controller.type, "improved_smc");
  EXPECT_EQ(s.controller.gains.number("lookahead"), 0.0);  // the paper's a = 0
  EXPECT_EQ(s.controller.limits.v_max, 1.5);               // the paper's limits by default
  EXPECT_EQ(s.controller.limits.w_max, 1.5);
  EXPECT_EQ(s.feedback, FeedbackSource::kGroundTruth);  // kinematic: the paper's ideal feedback
  EXPECT_EQ(s.encoders.pulses_per_revolution, 500);
  EXPECT_NEAR(s.robot.wheel_radius, 0.085, 1e-12);
}

TEST_F(ScenarioLoader, ModeOverrideChangesTheFeedbackDefault) {
  ScenarioLoadOptions options;
  options.mode_override = PlantMode::kPhysics;
  wmr::testing::WarningCapture capture;
  std::vector<std::string>& warnings = capture.lines;
  const Scenario s = parse_scenario(text(base_lines()), file_, options);
  EXPECT_EQ(s.mode, PlantMode::kPhysics);
  EXPECT_EQ(s.feedback, FeedbackSource::kOdometry);
  // Never silently: the file's kinematic mode would have used ground truth.
  EXPECT_EQ(warnings, (std::vector<std::string>{
                          "s.yaml: --mode physics also makes the feedback odometry (the "
                          "kinematic mode's is ground_truth); set feedback: in the scenario to "
                          "keep one"}));
  warnings.clear();
  parse_scenario(text(base_lines()), file_);      // no override: nothing to say
  options.mode_override = PlantMode::kKinematic;  // the file's own mode: nothing either
  parse_scenario(text(base_lines()), file_, options);
  EXPECT_TRUE(warnings.empty());
}

TEST_F(ScenarioLoader, ResolvesTheRobotAgainstTheScenarioFolder) {
  const auto dir = std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios";
  const Scenario s = parse_scenario(with_line(2, "robot: ../robots/paper_wmr/paper_wmr.urdf"),
                                    dir / "virtual.yaml");
  EXPECT_TRUE(std::filesystem::equivalent(s.robot_file, kRobot));
}

TEST_F(ScenarioLoader, UnknownKey) {
  EXPECT_EQ(error_of(with_line(6, "  dtt: 0.001")),
            "s.yaml:6:3: physics.dt: missing required key (got physics without it)");
  EXPECT_EQ(error_of(with_extra("colour: red")),
            "s.yaml:13:1: colour: unknown key, expected one of communication, controller, "
            "disturbances, drive_joints, duration, encoders, expect, feedback, initial_pose, "
            "initial_velocity, log, metrics, mode, motors, name, obstacles, package_paths, "
            "payload, physics, render, robot, robot_args, "
            "seed, terrain, track_width, trajectory, uncertainty "
            "(got colour)");
  EXPECT_EQ(error_of(with_line(7, "trajectory: {type: line, speed: 1.0, angular_speed: 1.0}")),
            "s.yaml:7:38: trajectory.angular_speed: unknown key, expected one of speed, start, "
            "type (got angular_speed)");
}

TEST_F(ScenarioLoader, MissingKey) {
  EXPECT_EQ(error_of(with_line(4, "seed: 3")),
            "s.yaml:1:1: duration: missing required key (got a document without it)");
}

// A gain left out, or the whole gains map, takes the law's registered default (the
// paper's choice for improved_smc, every gain 1, section 3.2); each one written is read.
TEST_F(ScenarioLoader, GainsLeftOutTakeTheLawsDefaults) {
  const Scenario some = parse_scenario(
      with_line(12, "  gains: {c: 0.5, k: 2.0, eps1: 1.0, eps2: 1.0, h1: 1.0}"), file_);
  EXPECT_EQ(some.controller.gains.number("c"), 0.5);
  EXPECT_EQ(some.controller.gains.number("k"), 2.0);
  EXPECT_EQ(some.controller.gains.number("h2"), 1.0);
  auto lines = base_lines();
  lines.pop_back();  // no gains: at all
  const Scenario none = parse_scenario(text(lines), file_);
  for (const char* gain : {"c", "k", "eps1", "eps2", "h1", "h2"}) {
    EXPECT_EQ(none.controller.gains.number(gain), 1.0) << gain;
  }
  EXPECT_EQ(none.controller.gains.number("lookahead"), 0.0);
  lines[9] = "  type: kanayama";  // critically damped: ktheta = 2 sqrt(ky)
  const Scenario kanayama = parse_scenario(text(lines), file_);
  EXPECT_EQ(kanayama.controller.gains.number("kx"), 1.0);
  EXPECT_EQ(kanayama.controller.gains.number("ky"), 1.0);
  EXPECT_EQ(kanayama.controller.gains.number("ktheta"), 2.0);
  EXPECT_EQ(error_of(with_line(12, "  gains: {c: -1}")),
            "s.yaml:12:14: controller.gains.c: must be >= 0 (got -1)");
}

// The first-scenario template (scenarios/templates/first_scenario.yaml) holds exactly the
// required keys: it loads, and without any one of its keys it does not.
TEST(FirstScenarioTemplate, HoldsExactlyTheRequiredKeys) {
  const std::filesystem::path file =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios/templates/first_scenario.yaml";
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GT(lines.size(), 10u);
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  const Scenario s = parse_scenario(text, file);
  EXPECT_EQ(s.controller.type, "improved_smc");
  EXPECT_EQ(s.controller.gains.number("h2"), 1.0);  // left out: the paper's gain
  int keys = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#' || line == "controller:") continue;
    ++keys;
    std::string without;
    for (std::size_t j = 0; j < lines.size(); ++j) {
      if (j != i) without += lines[j] + "\n";
    }
    try {
      parse_scenario(without, file);
      ADD_FAILURE() << "loads without its line " << i + 1 << ": " << line;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("missing required key"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(keys, 8);  // name robot duration physics trajectory initial_pose type period
}

// Independent problems come in one pass, in line order: every key problem (a misspelt
// required key, an unknown one, in a section too) and the first bad value; later values
// may depend on a bad one, so no second value problem is reported. They came one at a
// time: a first scenario took six runs.
TEST_F(ScenarioLoader, AllKeyProblemsAndTheFirstBadValueComeInOnePass) {
  auto lines = base_lines();
  lines[3] = "duraton: 5.0";  // 4: misspelt, required
  lines[5] = "  dt: -0.001";  // 6: the first bad value
  lines[6] = "trajectory: {type: circle, speed: -1.0, angular_speed: 1.0}";  // 7: not reported
  lines.push_back("colour: red");                                            // 13: unknown
  lines.push_back("physics_extra: 1");                                       // 14: unknown
  try {
    parse_scenario(text(lines), file_);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    const std::vector<std::string> messages = e.messages();
    ASSERT_EQ(messages.size(), 4u) << e.what();
    EXPECT_EQ(messages[0],
              "s.yaml:4:1: duraton: unknown key, did you mean duration? (got duraton)");
    EXPECT_EQ(messages[1].rfind("s.yaml:6:7: physics.dt: must be ", 0), 0u) << messages[1];
    EXPECT_EQ(messages[2].rfind("s.yaml:13:1: colour: unknown key", 0), 0u) << messages[2];
    EXPECT_EQ(messages[3].rfind("s.yaml:14:1: physics_extra: unknown key", 0), 0u) << messages[3];
    EXPECT_EQ(std::string(e.what()), messages[0]);  // what() stays the first, one line
  }
}

TEST_F(ScenarioLoader, DuplicateKey) {
  EXPECT_EQ(error_of(with_extra("duration: 6.0")),
            "s.yaml:13:1: duration: duplicate key (got duration)");
}

TEST_F(ScenarioLoader, WrongType) {
  EXPECT_EQ(error_of(with_line(6, "  dt: fast")),
            "s.yaml:6:7: physics.dt: expected a number (got fast)");
  EXPECT_EQ(error_of(with_line(8, "initial_pose: [0.0, -0.5]")),
            "s.yaml:8:15: initial_pose: expected a list of 3 numbers (got [0.0, -0.5])");
  EXPECT_EQ(error_of(with_line(7, "trajectory: circle")),
            "s.yaml:7:13: trajectory: expected a map (got circle)");
  EXPECT_EQ(error_of(with_line(8, "initial_pose: {x: 1}")),
            "s.yaml:8:15: initial_pose: expected a list of 3 numbers (got a map)");
  EXPECT_EQ(error_of(with_line(1, "name: [a, b]")),
            "s.yaml:1:7: name: expected a string (got [a, b])");
}

TEST_F(ScenarioLoader, BadValues) {
  EXPECT_EQ(error_of(with_line(6, "  dt: -0.001")),
            "s.yaml:6:7: physics.dt: must be > 0 (got -0.001)");
  EXPECT_EQ(error_of(with_line(6, "  dt: 0")), "s.yaml:6:7: physics.dt: must be > 0 (got 0)");
  EXPECT_EQ(error_of(with_line(11, "  period: 0.0015")),
            "s.yaml:11:11: controller.period: must be a positive multiple of physics.dt = "
            "0.001 (got 0.0015)");
  EXPECT_EQ(error_of(with_line(11, "  period: 0.0005")),
            "s.yaml:11:11: controller.period: must be a positive multiple of physics.dt = "
            "0.001 (got 0.0005)");
  EXPECT_EQ(
      error_of(with_line(12, "  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: -1, h2: 1.0}")),
      "s.yaml:12:53: controller.gains.h1: must be >= 0 (got -1)");
  EXPECT_EQ(error_of(with_line(4, "duration: 0.0001")),
            "s.yaml:4:11: duration: must be at least one physics.dt (got 0.0001)");
}

TEST_F(ScenarioLoader, NotANumber) {
  EXPECT_EQ(error_of(with_line(6, "  dt: .nan")),
            "s.yaml:6:7: physics.dt: must be finite (got .nan)");
  EXPECT_EQ(error_of(with_line(4, "duration: .inf")),
            "s.yaml:4:11: duration: must be finite (got .inf)");
}

// A misspelt required key is reported at its own line as the key it was meant to be; it
// was "s.yaml:1:1: duration: missing required key". Names under four characters are
// never guessed (kx and ky are both real).
TEST_F(ScenarioLoader, AMisspeltRequiredKeyIsNamedAtItsOwnLine) {
  EXPECT_EQ(error_of(with_line(4, "duraton: 2.0")),
            "s.yaml:4:1: duraton: unknown key, did you mean duration? (got duraton)");
}

TEST_F(ScenarioLoader, UnknownTypes) {
  EXPECT_EQ(error_of(with_line(10, "  type: pid")),
            "s.yaml:10:9: controller.type: expected one of " + testing::controller_types() +
                " (got pid)");
  EXPECT_EQ(error_of(with_line(7, "trajectory: {type: spiral, speed: 1.0}")),
            "s.yaml:7:20: trajectory.type: expected one of " + testing::trajectory_types() +
                " (got spiral)");
  EXPECT_EQ(error_of(with_line(3, "mode: dynamic")),
            "s.yaml:3:7: mode: expected one of kinematic, physics (got dynamic)");
}

TEST_F(ScenarioLoader, ReferenceBeyondTheCommandLimits) {
  EXPECT_EQ(error_of(with_line(7, "trajectory: {type: circle, speed: 2.0, angular_speed: 1.0}")),
            "s.yaml:7:13: trajectory: the reference exceeds the command limits (peak speed 2 "
            "m/s at t = 0 s against v = 1.5, peak turn rate 1 rad/s at t = 0 s against w = "
            "1.5) (got a map)");
}

TEST_F(ScenarioLoader, ReferenceOverAHugeHorizonIsCheckedAtBoundedCost) {
  // 1e9 control periods of one figure eight: checked at every 10^4-th instant, not all.
  auto lines = base_lines();
  lines[3] = "duration: 1.0e6";
  lines[10] = "  period: 0.001";
  lines[6] = "trajectory: {type: figure_eight, half_width: 1.0e5, period: 1.0e6}";
  // Its log (1e9 rows) is over the size guard; the horizon is what is checked here.
  ScenarioLoadOptions huge_log;
  huge_log.allow_huge_runs = true;
  EXPECT_NO_THROW(parse_scenario(text(lines), file_, huge_log));
  lines[6] = "trajectory: {type: figure_eight, half_width: 1.0e6, period: 1.0e6}";
  const std::string message = error_of(text(lines));
  EXPECT_EQ(message.rfind("s.yaml:7:13: trajectory: the reference exceeds the command limits "
                          "(peak speed ",
                          0),
            0u)
      << message;
}

TEST_F(ScenarioLoader, WaypointWhoseStepIsLostInThePathsLength) {
  // 0.71 m after 1e16 m rounds away: the spline's chord parameters would stop increasing.
  EXPECT_EQ(
      error_of(with_line(7,
                         "trajectory: {type: waypoints, points: [[0, 1.0e16], [0, 0.5], [0.5, 0]], "
                         "speed: 1.0}")),
      "s.yaml:7:63: trajectory.points[2]: is too close to the point before it to measure "
      "against the path's length up to it (1e+16 m) (got [0.5, 0])");
}

TEST_F(ScenarioLoader, UnknownExpectMetric) {
  const std::string message = error_of(with_extra("expect: {rms_error: {max: 1.0}}"));
  EXPECT_EQ(message.substr(0, 60), "s.yaml:13:10: expect.rms_error: unknown metric, expected one");
  EXPECT_NE(message.find("(got rms_error)"), std::string::npos) << message;
  EXPECT_EQ(error_of(with_extra("expect: {rms_position_error_m: {maximum: 1.0}}")),
            "s.yaml:13:33: expect.rms_position_error_m.maximum: unknown key, expected one of "
            "max, min (got maximum)");
}

TEST_F(ScenarioLoader, MissingOrUnreadableRobot) {
  EXPECT_EQ(error_of(with_line(2, "robot: nowhere.urdf")),
            "s.yaml:2:8: robot: no such file: nowhere.urdf (got nowhere.urdf)");
  EXPECT_EQ(error_of(with_line(2, "robot: " + std::string(WMRSIM_SOURCE_DIR) + "/robots")),
            "s.yaml:2:8: robot: not a regular file: " + std::string(WMRSIM_SOURCE_DIR) +
                "/robots (got " + std::string(WMRSIM_SOURCE_DIR) + "/robots)");
}

TEST_F(ScenarioLoader, RobotWithoutTheNamedDriveJoints) {
  EXPECT_EQ(error_of(with_extra("drive_joints: {left: left_wheel_joint, right: caster_joint}")),
            kRobot +
                ": drive_joints.right: no joint named 'caster_joint' (got joints: "
                "caster_swivel_joint, caster_wheel_joint, left_wheel_joint, "
                "right_wheel_joint)");
}

const std::string kXacroPackages =
    (std::filesystem::path(WMRSIM_SOURCE_DIR) / "tests/data/robots/xacro").string();
const std::string kXacroRobot = kXacroPackages + "/wmr_xacro_description/urdf/diffbot.urdf.xacro";

// The base scenario on the xacro test robot, which declares the args prefix, use_caster
// (a ball caster, else a skid) and payload_mass (added to the chassis), then `extra`.
std::string xacro_scenario(const std::string& extra) {
  std::string out;
  for (const std::string& line : base_lines()) {
    out += (line.rfind("robot: ", 0) == 0 ? "robot: " + kXacroRobot : line) + "\n";
  }
  return out + "package_paths: [" + kXacroPackages + "]\n" + extra + "\n";
}

TEST_F(ScenarioLoader, RobotArgsReachTheXacroRobot) {
  const Scenario defaults = parse_scenario(xacro_scenario(""), file_);
  EXPECT_TRUE(defaults.robot_args.empty());
  EXPECT_TRUE(defaults.robot.urdf->getLink("caster"));
  EXPECT_NEAR(defaults.robot.total_mass, 11.2, 1e-12);  // dimensions.yaml: 10 + 2 x 0.5 + 0.2

  // Each value is kept as its text as written, as `xacro FILE use_caster:=false` has it.
  const Scenario skid =
      parse_scenario(xacro_scenario("robot_args: {use_caster: false, payload_mass: 2.50}"), file_);
  EXPECT_EQ(skid.robot_args, (std::map<std::string, std::string>{{"payload_mass", "2.50"},
                                                                 {"use_caster", "false"}}));
  EXPECT_FALSE(skid.robot.urdf->getLink("caster"));
  EXPECT_TRUE(skid.robot.urdf->getLink("skid"));
  EXPECT_NEAR(skid.robot.total_mass, 13.7, 1e-12);  // 11.2 + the 2.5 kg payload

  // A string arg renames the drive joints, which the scenario then names.
  const Scenario prefixed = parse_scenario(
      xacro_scenario("robot_args: {prefix: r1_}\n"
                     "drive_joints: {left: r1_left_wheel_joint, right: r1_right_wheel_joint}"),
      file_);
  EXPECT_TRUE(prefixed.robot.urdf->getLink("r1_base_link"));
  EXPECT_NEAR(prefixed.robot.track_width, 0.36, 1e-12);
}

TEST_F(ScenarioLoader, RobotArgsAreKeysOfTheRobotModelCache) {
  RobotModelCache cache;
  ScenarioLoadOptions options;
  options.robot_cache = &cache;
  const Scenario caster = parse_scenario(xacro_scenario(""), file_, options);
  const Scenario skid =
      parse_scenario(xacro_scenario("robot_args: {use_caster: false}"), file_, options);
  const Scenario caster_again = parse_scenario(xacro_scenario(""), file_, options);
  EXPECT_TRUE(caster.robot.urdf->getLink("caster"));
  EXPECT_TRUE(skid.robot.urdf->getLink("skid"));
  EXPECT_EQ(caster_again.robot.urdf, caster.robot.urdf);  // the same model, from the cache
}

TEST_F(ScenarioLoader, RobotArgsAreSweepableKeys) {
  EXPECT_FALSE(scenario_key_problem({"robot_args", "payload_mass"}));
  EXPECT_EQ(scenario_key_problem({"robot_args", "payload_mass", "x"})->message,
            "payload_mass is a number, string or boolean, not a map");
}

TEST_F(ScenarioLoader, BadRobotArgs) {
  EXPECT_EQ(error_of(xacro_scenario("robot_args: [use_caster]")),
            "s.yaml:14:13: robot_args: expected a map (got [use_caster])");
  EXPECT_EQ(error_of(xacro_scenario("robot_args: {use_caster: [1, 2]}")),
            "s.yaml:14:26: robot_args.use_caster: expected a number, string or boolean "
            "(got [1, 2])");
  EXPECT_EQ(error_of(xacro_scenario("robot_args: {prefix: ~}")),
            "s.yaml:14:22: robot_args.prefix: expected a number, string or boolean (got null)");
  EXPECT_EQ(error_of(xacro_scenario("robot_args: {\"\": r1_}")),
            "s.yaml:14:14: robot_args: expected an arg name (got an empty string)");
  EXPECT_EQ(error_of(xacro_scenario("robot_args: {use_caster: false, use_caster: true}")),
            "s.yaml:14:33: robot_args.use_caster: duplicate key (got use_caster)");
  // xacro would ignore an arg the file does not declare; a misspelt one is an error here.
  EXPECT_EQ(error_of(xacro_scenario("robot_args: {use_caster: false, use_castor: false}")),
            "s.yaml:14:33: robot_args.use_castor: " + kXacroRobot +
                ": no <xacro:arg name=\"use_castor\"> (it declares prefix, use_caster, "
                "payload_mass) (got use_castor)");
  EXPECT_EQ(error_of(with_extra("robot_args: {use_caster: false}")),
            "s.yaml:13:14: robot_args.use_caster: " + kRobot +
                ": not xacro, so it takes no arg 'use_caster' (got use_caster)");
}

TEST_F(ScenarioLoader, YamlSyntaxError) {
  EXPECT_EQ(error_of(with_line(7, "trajectory: {type: circle, speed: 1.0")),
            "s.yaml:8:13: yaml: end of map flow not found");
}

TEST_F(ScenarioLoader, EmptyDocument) {
  EXPECT_EQ(error_of(""),
            "s.yaml:1:1: (document): expected a map of scenario keys (got an empty document)");
  EXPECT_EQ(error_of("# only a comment\n"),
            "s.yaml:1:1: (document): expected a map of scenario keys (got an empty document)");
}

TEST_F(ScenarioLoader, RefusesAbsurdWork) {
  // 1e7 s at dt = 1e-3 is 1e10 steps, over the 1e9 guard.
  const std::string yaml = with_line(4, "duration: 1.0e7");
  EXPECT_EQ(error_of(yaml),
            "s.yaml:4:11: duration: asks for 1e+10 physics steps, more than 1e+09; pass "
            "--allow-huge to run it anyway (got 1.0e7)");
  ScenarioLoadOptions force;
  force.allow_huge_runs = true;
  EXPECT_NO_THROW(parse_scenario(yaml, file_, force));
}

TEST_F(ScenarioLoader, RefusesALogTooLargeToWrite) {
  // 3e5 s at 1 kHz is 3e8 steps (under the step guard), but one log row per step: about
  // 3e8 rows x 52 values x 16 bytes = 232 GiB, over the 8 GiB guard. At the control rate
  // (3e6 rows, 1.9 GiB) the same run is accepted.
  auto lines = base_lines();
  lines[3] = "duration: 3.0e5";
  lines.push_back("log: {rate: physics}");
  EXPECT_EQ(error_of(text(lines)),
            "s.yaml:13:13: log.rate: the log would take about 232 GiB (300000002 rows), more than "
            "8 GiB; pass --allow-huge to write it anyway (got physics)");
  ScenarioLoadOptions force;
  force.allow_huge_runs = true;
  EXPECT_NO_THROW(parse_scenario(text(lines), file_, force));
  lines.pop_back();
  EXPECT_NO_THROW(parse_scenario(text(lines), file_));
}

TEST_F(ScenarioLoader, RefusesASecondDocument) {
  // Extra documents were ignored, even one with a syntax error. A leading "---" opens the
  // one document; a stray ',' at a document's start (which made yaml-cpp's LoadAll loop
  // forever) is a syntax error like any other.
  EXPECT_EQ(error_of(with_extra("---\nname: other")),
            "s.yaml:13:1: yaml: a second YAML document; the file must hold one (got ---)");
  EXPECT_EQ(error_of(with_extra("---\n[unclosed")),
            "s.yaml:13:1: yaml: a second YAML document; the file must hold one (got ---)");
  EXPECT_EQ(error_of(with_extra("...\nname: other")),
            "s.yaml:14:1: yaml: a second YAML document; the file must hold one (got name: other)");
  EXPECT_NO_THROW(parse_scenario("---\n" + text(base_lines()), file_));
  EXPECT_NO_THROW(parse_scenario(text(base_lines()) + "...\n# the end\n", file_));
  EXPECT_THROW(parse_scenario(",\n" + text(base_lines()), file_), InputError);
}

TEST_F(ScenarioLoader, RefusesQuotedAndTaggedNumbersAndHexIntegers) {
  EXPECT_EQ(error_of(with_line(4, "duration: \"2.0\"")),
            "s.yaml:4:11: duration: expected a number, not a quoted string (got 2.0)");
  EXPECT_EQ(error_of(with_line(4, "duration: !metres 2.0")),
            "s.yaml:4:11: duration: expected a number, not a value tagged !metres (got 2.0)");
  EXPECT_EQ(error_of(with_extra("seed: 0x10")),
            "s.yaml:13:7: seed: expected a decimal integer (got 0x10)");
  // YAML's own tags stay numbers.
  EXPECT_NO_THROW(parse_scenario(with_line(4, "duration: !!float 2.0"), file_));
}

TEST_F(ScenarioLoader, RefusesControlCharactersInTheName) {
  // A newline or NUL in a name broke messages, sweep.manifest and folder names.
  EXPECT_EQ(error_of(with_line(1, "name: \"a\\nb\"")),
            "s.yaml:1:7: name: must not hold control characters (it names the output folder) "
            "(got a\\x0Ab)");
  EXPECT_EQ(error_of(with_line(1, "name: \"a\\0b\"")),
            "s.yaml:1:7: name: must not hold control characters (it names the output folder) "
            "(got a\\x00b)");
}

TEST_F(ScenarioLoader, RefusesRenderSettingsThatGiveNoPicture) {
  // fps below 1 / duration wrote no frame and no video, silently.
  EXPECT_EQ(error_of(with_extra("render: {fps: 0.1}")),
            "s.yaml:13:15: render.fps: gives no frame in duration = 5 s; must be at least 1 / "
            "duration (got 0.1)");
  EXPECT_EQ(
      error_of(with_extra("render: {camera: fixed, camera_position: [1, 2, 3], camera_target: "
                          "[1, 2, 0]}")),
      "s.yaml:13:68: render.camera_target: the fixed camera looks straight up or down (the "
      "view's up is +z); move camera_position sideways (got [1, 2, 0])");
}

}  // namespace
}  // namespace wmr
