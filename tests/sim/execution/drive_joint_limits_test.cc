// Tests the URDF's drive-joint <limit velocity effort> against what a scenario needs: the
// warning at load names the joint, the limit and the needs from the closed form; the limit
// still caps the wheels; a run that fails says how long the wheels sat at it.
#include "sim/execution/drive_joint_limits.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>

#include "sim/execution/run_execution.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

const fs::path kIdealCaster =
    fs::path(WMRSIM_SOURCE_DIR) / "tests/data/robots/paper_wmr_ideal_caster.urdf";

// The paper robot (r = 0.085 m, b = 0.504 m) on a 1 m circle at 0.5 m/s and 0.5 rad/s,
// command limits 1.5 m/s and 1.5 rad/s.
constexpr double kRadius = 0.085, kTrack = 0.504;
constexpr double kPathWheelSpeed = (0.5 + 0.5 * kTrack / 2) / kRadius;     // 7.36 rad/s
constexpr double kCommandWheelSpeed = (1.5 + 1.5 * kTrack / 2) / kRadius;  // 22.1 rad/s

std::string three_digits(double value) {
  std::ostringstream text;
  text << std::setprecision(3) << value;
  return text.str();
}

class DriveJointLimits : public ::testing::Test {
 protected:
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_);
  }
  /// The ideal-caster paper robot with `limit` on both drive joints (none when empty), and
  /// the circle scenario driving it for 10 s.
  Scenario scenario(const std::string& limit, const std::string& extra = "") {
    // A folder per process and test: ctest runs this binary's tests in parallel, and they
    // raced on one limited.urdf ("invalid XML: XML_ERROR_EMPTY_DOCUMENT").
    const fs::path dir = fs::path(::testing::TempDir()) /
                         ("drive_joint_limits_" + std::to_string(::getpid()) + "_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
    dir_ = dir;
    fs::create_directories(dir);
    std::ifstream in(kIdealCaster);
    std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at = 0;
         (at = urdf.find("<axis xyz=\"0 1 0\"/>\n  </joint>", at)) != std::string::npos;
         at += limit.size() + 10) {
      urdf.insert(at, limit);
    }
    urdf_ = dir / "limited.urdf";
    std::ofstream(urdf_) << urdf;
    const fs::path file = dir / "circle.yaml";
    std::ofstream(file) << "name: limited_circle\nrobot: " << urdf_.string()
                        << "\nmode: physics\nduration: 10.0\n"
                           "physics: {dt: 0.001, ground_friction: 0.9}\n"
                           "trajectory: {type: circle, speed: 0.5, angular_speed: 0.5, start: "
                           "[0, 0, 0]}\n"
                           "initial_pose: [0.0, 0.0, 0.0]\ninitial_velocity: [0.5, 0.5]\n"
                           "feedback: ground_truth\n"
                           "controller:\n  type: improved_smc\n  period: 0.1\n"
                           "  gains: {c: 1.0, k: 1.0, eps1: 0.5, eps2: 0.5, h1: 1.0, h2: 1.0}\n"
                           "  limits: {v: 1.5, w: 1.5}\n"
                        << extra;
    return load_scenario(file);
  }
  fs::path dir_;  // this test's own folder
  fs::path urdf_;
};

TEST_F(DriveJointLimits, TheNeedsAreTheClosedForms) {
  const DriveWheelNeeds needs = drive_wheel_needs(scenario(""));
  // A circle at constant speeds: the outer wheel's (u_r + w_r b / 2) / r throughout, and
  // no acceleration.
  EXPECT_NEAR(needs.path_speed, kPathWheelSpeed, 1e-9);
  EXPECT_NEAR(needs.command_speed, kCommandWheelSpeed, 1e-9);
  EXPECT_NEAR(needs.path_torque, 0.0, 1e-9);
  // size_motors: 0.9 mu m g r / n, m = 34 kg, mu = 0.9.
  EXPECT_NEAR(needs.peak_torque, 0.9 * 0.9 * 34.0 * 9.81 * kRadius / 2, 1e-9);
}

TEST_F(DriveJointLimits, ALimitBelowTheNeedsIsNamedAtLoad) {
  const Scenario limited = scenario("<limit effort=\"2\" velocity=\"3.5\"/>\n    ");
  const std::string file = urdf_.string();
  const auto velocity = [&](const std::string& joint) {
    return file + ": joint '" + joint +
           "': <limit velocity=\"3.5\"> caps the wheel at 3.5 rad/s, below the " +
           three_digits(kPathWheelSpeed) + " rad/s the reference path needs and " +
           three_digits(kCommandWheelSpeed) +
           " rad/s the command limits allow (the motors are sized to the limit)";
  };
  const auto effort = [&](const std::string& joint) {
    return file + ": joint '" + joint +
           "': <limit effort=\"2\"> caps the wheel at 2 N m, below the 0 N m the reference "
           "path's accelerations need and " +
           three_digits(0.9 * 0.9 * 34.0 * 9.81 * kRadius / 2) +
           " N m the motors would be sized to for a step command (the motors are sized to the "
           "limit)";
  };
  EXPECT_EQ(drive_limit_warnings(limited),
            (std::vector<std::string>{velocity("left_wheel_joint"), effort("left_wheel_joint"),
                                      velocity("right_wheel_joint"), effort("right_wheel_joint")}));
  // Limits above every need, or motors the scenario gives, warn of nothing.
  EXPECT_TRUE(
      drive_limit_warnings(scenario("<limit effort=\"50\" velocity=\"30\"/>\n    ")).empty());
  Scenario own_motors = scenario("<limit effort=\"100\" velocity=\"3.5\"/>\n    ");
  own_motors.motors = MotorConfig{};
  EXPECT_TRUE(drive_limit_warnings(own_motors).empty());
}

/// The largest drive-wheel speed of a run after its first second [rad/s] (the run starts
/// rolling at the circle's wheel speeds, which the motors then brake to what they can give).
class FastestWheel final : public RunObserver {
 public:
  void on_step(const StepRecord& r) override {
    if (r.t < 1.0) return;
    fastest = std::max({fastest, std::abs(r.plant->wheel_w_l), std::abs(r.plant->wheel_w_r)});
  }
  double fastest{0.0};
};

TEST_F(DriveJointLimits, TheLimitStillCapsTheWheelsAndAFailedRunSaysForHowLong) {
  // Capped at 3.5 rad/s the wheels give at most 0.30 m/s where the circle asks 0.5 m/s:
  // the robot falls behind, and the outer wheel (7.36 rad/s wanted) sits at the cap.
  FastestWheel wheel;
  RunObserver* observers[] = {&wheel};
  const RunOutcome capped =
      execute_run(scenario("<limit effort=\"100\" velocity=\"3.5\"/>\n    "), {}, observers);
  EXPECT_NE(capped.result.status, RunStatus::kOk);
  // The cap is the motors' no-load speed, not a clamp: the robot's momentum can turn a
  // wheel a little faster, against the motor then braking (3.61 rad/s measured); the
  // uncapped outer wheel would turn at 7.36.
  EXPECT_LE(wheel.fastest, 3.5 * 1.05);
  EXPECT_GE(wheel.fastest, 3.5 * 0.9);
  const std::regex held(
      ".*the wheels sat at a URDF limit for ([0-9.]+) s of the 10 s run \\(([0-9.]+) %\\): "
      "<limit velocity=\"3.5\"> of joint '(left|right)_wheel_joint' \\(the motors at full "
      "voltage\\) ([0-9.]+) %$");
  std::smatch match;
  ASSERT_TRUE(std::regex_match(capped.result.reason, match, held)) << capped.result.reason;
  EXPECT_GT(std::stod(match[2].str()), 80.0) << capped.result.reason;
  EXPECT_NEAR(std::stod(match[1].str()), std::stod(match[2].str()) / 10.0, 0.1);

  // Without the limit the same run tracks, and says nothing of limits.
  const RunOutcome free = execute_run(scenario(""), {});
  EXPECT_EQ(free.result.status, RunStatus::kOk) << free.result.reason;
  EXPECT_EQ(free.result.reason.find("URDF limit"), std::string::npos);
}

}  // namespace
}  // namespace wmr
