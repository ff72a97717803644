// Tests loading the paths a user brings: `type: csv` (samples in a file) and
// `type: waypoints` load into their registered references, and every kind of bad
// input gives its whole one-line message, "FILE:LINE:COL: key.path: what (got X)" in
// the scenario or "CSVFILE:LINE: what (got X)" in the samples.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

const std::string kRobot =
    (fs::path(WMRSIM_SOURCE_DIR) / "robots/paper_wmr/paper_wmr.urdf").string();

/// A valid kinematic scenario of `duration` seconds on `trajectory` (line 7).
std::string scenario_on(const std::string& trajectory, const std::string& duration = "2.0") {
  const std::vector<std::string> lines{
      "name: t",
      "robot: " + kRobot,
      "mode: kinematic",
      "duration: " + duration,
      "physics:",
      "  dt: 0.001",
      "trajectory: " + trajectory,
      "initial_pose: [0.0, -0.5, 0.0]",
      "controller:",
      "  type: improved_smc",
      "  period: 0.1",
      "  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}",
  };
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

/// The unit circle at `speed` m/s (radius speed / 1 rad/s) sampled every 0.1 s for
/// `seconds`, with a theta column `theta_offset` off the heading when asked for.
std::string circle_csv(double seconds, double speed = 1.0, bool theta = false,
                       double theta_offset = 0.0) {
  std::string text = theta ? "t,x,y,theta\n" : "t,x,y\n";
  char row[160];
  for (int i = 0; i * 0.1 <= seconds + 1e-9; ++i) {
    const double t = i / 10.0;
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g", t, speed * std::sin(t),
                  speed * (1.0 - std::cos(t)));
    text += row;
    if (theta) {
      std::snprintf(row, sizeof row, ",%.17g", t + theta_offset);
      text += row;
    }
    text += "\n";
  }
  return text;
}

class BroughtPathLoading : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("brought_path_loading_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  Scenario load(const std::string& yaml) const { return parse_scenario(yaml, dir_ / "s.yaml"); }
  std::string error_of(const std::string& yaml) const {
    try {
      load(yaml);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  /// The error of a csv scenario on `csv`, written as path.csv.
  std::string csv_error(const std::string& csv, const std::string& duration = "2.0") const {
    write("path.csv", csv);
    return error_of(scenario_on("{type: csv, file: path.csv}", duration));
  }

  fs::path dir_;
};

TEST_F(BroughtPathLoading, LoadsSamplesFromACsvFileRelativeToTheScenario) {
  fs::create_directories(dir_ / "paths");
  write("paths/circle.csv", "# a comment, then the header\n\n" + circle_csv(3.0, 1.0, true));
  const Scenario s = load(scenario_on("{type: csv, file: paths/circle.csv}"));
  EXPECT_EQ(s.trajectory.type, "csv");
  const SampleTable& table = s.trajectory.parameters.samples("file");
  EXPECT_EQ(table.source, at("paths/circle.csv"));
  EXPECT_EQ(table.columns, (std::vector<std::string>{"t", "x", "y", "theta"}));
  EXPECT_EQ(table.rows(), 31u);
  EXPECT_EQ(table.lines.front(), 4);  // after the comment, the blank line and the header
  // The reference starts at the first sample, heading along +x at 1 m/s and 1 rad/s.
  const ReferenceSample r = make_reference_trajectory(s.trajectory)->sample(0.0);
  EXPECT_NEAR(r.pose.x, 0.0, 1e-12);
  EXPECT_NEAR(r.pose.theta, 0.0, 1e-3);
  EXPECT_NEAR(r.u_r, 1.0, 1e-4);
  EXPECT_NEAR(r.w_r, 1.0, 1e-2);
  // Copies of the scenario share the samples read once.
  const Scenario copy = s;
  EXPECT_EQ(&copy.trajectory.parameters.samples("file"), &table);
}

TEST_F(BroughtPathLoading, MissingCsvFile) {
  EXPECT_EQ(error_of(scenario_on("{type: csv, file: absent.csv}")),
            at("s.yaml") + ":7:31: trajectory.file: no such file: " + at("absent.csv") +
                " (got absent.csv)");
  fs::create_directories(dir_ / "folder");
  EXPECT_EQ(error_of(scenario_on("{type: csv, file: folder}")),
            at("s.yaml") + ":7:31: trajectory.file: not a regular file: " + at("folder") +
                " (got folder)");
  EXPECT_EQ(error_of(scenario_on("{type: csv}")),
            at("s.yaml") +
                ":7:13: trajectory.file: missing required key (got trajectory without "
                "it)");
  EXPECT_EQ(error_of(scenario_on("{type: csv, file: [a, b]}")),
            at("s.yaml") + ":7:31: trajectory.file: expected a string (got [a, b])");
}

TEST_F(BroughtPathLoading, UnreadableCsvFile) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  write("locked.csv", circle_csv(2.0));
  fs::permissions(dir_ / "locked.csv", fs::perms::none);
  EXPECT_EQ(error_of(scenario_on("{type: csv, file: locked.csv}")),
            at("locked.csv") + ": cannot be read (Permission denied)");
}

TEST_F(BroughtPathLoading, BadHeader) {
  EXPECT_EQ(csv_error("time,x,y\n0,0,0\n"),
            at("path.csv") + ":1: expected the header t,x,y or t,x,y,theta (got time,x,y)");
  EXPECT_EQ(csv_error("# samples\nt,x,y,heading\n0,0,0,0\n"),
            at("path.csv") + ":2: expected the header t,x,y or t,x,y,theta (got t,x,y,heading)");
  EXPECT_EQ(csv_error(""),
            at("path.csv") + ":1: expected the header t,x,y or t,x,y,theta (got an empty file)");
  EXPECT_EQ(csv_error("\xE9t,x,y\n"), at("path.csv") + ":1: not valid UTF-8 (got byte 0xE9)");
}

TEST_F(BroughtPathLoading, NotANumber) {
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,0.1,abc\n"),
            at("path.csv") + ":3: column y: expected a number (got abc)");
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,,0\n"),
            at("path.csv") + ":3: column x: expected a number (got an empty field)");
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,nan,0\n"),
            at("path.csv") + ":3: column x: must be finite (got nan)");
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,1e999,0\n"),
            at("path.csv") + ":3: column x: number out of range (got 1e999)");
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,0.1\n"),
            at("path.csv") + ":3: expected 3 values (t, x, y) as in the header (got 2)");
}

TEST_F(BroughtPathLoading, FewerThanFourRows) {
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,0.1,0\n0.2,0.2,0\n"),
            at("path.csv") + ":1: expected at least 4 rows of samples after the header (got 3)");
}

TEST_F(BroughtPathLoading, TimeNotStrictlyIncreasing) {
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,0.1,0\n0.2,0.2,0\n0.2,0.3,0\n0.4,0.4,0\n"),
            at("path.csv") +
                ":5: t must increase strictly from row to row, after 0.2 on line 4 "
                "(got 0.2)");
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,0.1,0\n# a pause\n0.05,0.2,0\n0.4,0.4,0\n"),
            at("path.csv") +
                ":5: t must increase strictly from row to row, after 0.1 on line 3 "
                "(got 0.05)");
}

TEST_F(BroughtPathLoading, PathThatStops) {
  // A sample that repeats the position before it.
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,0.1,0\n0.2,0.1,0\n0.3,0.2,0\n0.4,0.3,0\n"),
            at("path.csv") +
                ":4: the path stops: this sample repeats the position of the one "
                "before it (got x = 0.1, y = 0)");
  // x = s^2 - 2 s, y = 0.005 s on s = 0, 0.4, ..., 2: the splines reproduce it, so the
  // speed sqrt((2 s - 2)^2 + 0.005^2) falls to 0.005 m/s at s = 1, in the interval from
  // the sample at s = 0.8 (line 4).
  std::string csv = "t,x,y\n";
  for (double s : {0.0, 0.4, 0.8, 1.2, 1.6, 2.0}) {
    csv += std::to_string(s) + "," + std::to_string(s * s - 2.0 * s) + "," +
           std::to_string(0.005 * s) + "\n";
  }
  EXPECT_EQ(csv_error(csv), at("path.csv") +
                                ":4: the path stops: its speed falls below 0.01 m/s "
                                "at t = 1 s, from this sample on (got 0.005 m/s)");
}

TEST_F(BroughtPathLoading, PathThatReverses) {
  // Along +x, then back at 135 degrees: the path turns back at the third sample.
  EXPECT_EQ(csv_error("t,x,y\n0,0,0\n0.1,0.1,0\n0.2,0.2,0\n0.3,0.1,0.1\n0.4,0,0.2\n"),
            at("path.csv") +
                ":4: the path reverses: its direction turns by pi/2 or more at this "
                "sample (got 2.35619 rad)");
  // A circle recorded driving backward: theta is the heading plus pi.
  EXPECT_EQ(csv_error(circle_csv(2.0, 1.0, true, std::numbers::pi)),
            at("path.csv") +
                ":2: the path runs backward: theta is more than pi/2 from its "
                "direction of travel, -0.000178658 rad (got 3.14159)");
}

TEST_F(BroughtPathLoading, PathBeyondTheCommandLimits) {
  // The circle of radius 2 m at 2 m/s, against v = 1.5 m/s: the existing check, over
  // the whole path. The spline's speed at the samples is 2 (1 - h^4/180) inside and a
  // little more at its ends.
  EXPECT_EQ(csv_error(circle_csv(2.0, 2.0)),
            at("s.yaml") +
                ":7:13: trajectory: the reference exceeds the command limits (peak "
                "speed 2.00003 m/s at t = 0 s against v = 1.5, peak turn rate 1.007 "
                "rad/s at t = 0 s against w = 1.5) (got a map)");
}

TEST_F(BroughtPathLoading, PathThatEndsBeforeTheDuration) {
  EXPECT_EQ(csv_error(circle_csv(1.5), "2.0"),
            at("s.yaml") +
                ":7:31: trajectory.file: the path ends at t = 1.5 s, before duration "
                "= 2 s (got path.csv)");
  // A path that ends exactly at the duration is whole.
  EXPECT_EQ(csv_error(circle_csv(2.0), "2.0"), "no error");
}

TEST_F(BroughtPathLoading, CsvPathsTakeNoStart) {
  write("path.csv", circle_csv(2.0));
  EXPECT_EQ(error_of(scenario_on("{type: csv, file: path.csv, start: [1, 0, 0]}")),
            at("s.yaml") +
                ":7:41: trajectory.start: unknown key, expected one of file, type "
                "(got start)");
}

TEST_F(BroughtPathLoading, LoadsWaypoints) {
  const Scenario s =
      load(scenario_on("{type: waypoints, points: [[0, 0], [1, 0], [2, 0.5]], speed: 0.5}"));
  EXPECT_EQ(s.trajectory.type, "waypoints");
  EXPECT_EQ(s.trajectory.parameters.points("points").size(), 3u);
  EXPECT_EQ(s.trajectory.parameters.number("speed"), 0.5);
  const auto reference = make_reference_trajectory(s.trajectory);
  EXPECT_NEAR(reference->sample(1.3).u_r, 0.5, 1e-12);
}

TEST_F(BroughtPathLoading, BadWaypoints) {
  const std::string s = at("s.yaml");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0]], speed: 1.0}")),
            s + ":7:39: trajectory.points: expected a list of at least 2 points [x, y] (got 1 "
                "point)");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: 3, speed: 1.0}")),
            s + ":7:39: trajectory.points: expected a list of at least 2 points [x, y] (got 3)");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0], [0, 1], [0, 1]], speed: 1}")),
            s + ":7:56: trajectory.points[2]: repeats the point before it (got [0, 1])");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0], [a, 1]], speed: 1.0}")),
            s + ":7:49: trajectory.points[1][0]: expected a number (got a)");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0], [1, 2, 3]], speed: 1.0}")),
            s + ":7:48: trajectory.points[1]: expected a list of 2 numbers (got [1, 2, 3])");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0], [1, 0]]}")),
            s + ":7:13: trajectory.speed: missing required key (got trajectory without it)");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0], [1, 0]], speed: 0}")),
            s + ":7:64: trajectory.speed: must be > 0 (got 0)");
  EXPECT_EQ(
      error_of(scenario_on("{type: waypoints, points: [[0, 0], [9, 0]], speed: 1, start: [0, 0, "
                           "0]}")),
      s + ":7:67: trajectory.start: unknown key, expected one of points, speed, type (got start)");
}

TEST_F(BroughtPathLoading, WaypointsBeyondTheCommandLimitsOrTooShort) {
  // Two right-angle corners 1 m apart at 1 m/s: the spline turns them on a radius of
  // about 0.2 m, at 5.2 rad/s as the reference passes the corner point (1, 0).
  const std::string s = at("s.yaml");
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0], [1, 0], [1, 1], [2, 1]], "
                                 "speed: 1.0}")),
            s + ":7:13: trajectory: the reference exceeds the command limits (peak speed 1 m/s at "
                "t = 0 s against v = 1.5, peak turn rate 5.19829 rad/s at t = 1 s against w = "
                "1.5) (got a map)");
  // [0, 0] to [1, 0] at 0.5 m/s ends after 2 s; the duration is 3 s.
  EXPECT_EQ(error_of(scenario_on("{type: waypoints, points: [[0, 0], [1, 0]], speed: 0.5}", "3.0")),
            s + ":7:39: trajectory.points: the path ends at t = 2 s, before duration = 3 s (got a "
                "sequence)");
}

}  // namespace
}  // namespace wmr
