// PathProgressObserver: a run whose robot never followed, never reached, or left its path
// is told apart from one that tracked, on a straight reference along +x at 1 m/s.
#include "sim/run/path_progress.h"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>

#include "controller/line_trajectory.h"
#include "sim/plant/plant.h"
#include "sim/run/expectations.h"

namespace wmr {
namespace {

/// Feeds `observer` control ticks every 0.1 s over `duration` of a line at `speed`, the
/// robot at robot_at(t).
void feed(PathProgressObserver& observer, double duration,
          const std::function<Pose2(double)>& robot_at, double speed = 1.0) {
  const LineTrajectory line({0.0, 0.0, 0.0}, speed);
  const int ticks = static_cast<int>(duration / 0.1 + 0.5);
  for (int k = 0; k <= ticks; ++k) {
    const double t = 0.1 * k;
    PlantState plant;
    plant.pose = robot_at(t);
    StepRecord record;
    record.reset_to(100 * k, t, &line);
    record.plant = &plant;
    record.control_tick = true;
    record.final = k == ticks;
    observer.on_step(record);
  }
}

TEST(PathProgress, ARobotThatTracksPasses) {
  // 0.5 m to the right of the line, closing the gap as e^-t: within 0.25 m at t = 0.7 s.
  PathProgressObserver observer(0.05, false);
  feed(observer, 20.0, [](double t) { return Pose2{t, -0.5 * std::exp(-t), 0.0}; });
  EXPECT_EQ(observer.problem(), std::nullopt);
}

TEST(PathProgress, ARobotThatNeverLeavesItsStartFails) {
  // The reference covers 20 m; the robot 0: under 5 % of it.
  PathProgressObserver observer(0.05, false);
  feed(observer, 20.0, [](double) { return Pose2{0.0, 0.0, 0.0}; });
  ASSERT_TRUE(observer.problem().has_value());
  EXPECT_NE(observer.problem()->find("never followed its path: it moved 0 m while the "
                                     "reference moved 20 m"),
            std::string::npos)
      << *observer.problem();
}

TEST(PathProgress, ARobotThatDrivesAlongsideButNeverNearFails) {
  // 1 m off the line all along, parallel: it moves as far as the reference but its error
  // never falls to half of its 1 m start.
  PathProgressObserver observer(0.05, false);
  feed(observer, 20.0, [](double t) { return Pose2{t, 1.0, 0.0}; });
  ASSERT_TRUE(observer.problem().has_value());
  EXPECT_NE(observer.problem()->find("never reached its path"), std::string::npos);
}

TEST(PathProgress, ARunTooShortToTellPasses) {
  // Still robot, but the reference moves 0.08 m (< 0.1 m); offset robot over 3 m of
  // reference travel (< 10 x its 1 m start error): neither can be judged.
  PathProgressObserver still(0.05, false);
  feed(
      still, 0.2,
      [](double) {
        return Pose2{0.0, 0.0, 0.0};
      },
      0.4);
  EXPECT_EQ(still.problem(), std::nullopt);
  PathProgressObserver offset(0.05, false);
  feed(offset, 3.0, [](double t) { return Pose2{t, 1.0, 0.0}; });
  EXPECT_EQ(offset.problem(), std::nullopt);
}

// Far from the path, on this 20 m line: max(0.5 min(20 m, 4 m), 2 e_0 + 0.05 m) = 2 m for a
// robot that starts on it (e_0 = 0).
TEST(PathProgress, ARobotThatStartsOnItsPathAndDriftsAwayFails) {
  // On the line for 5 s, then drifting sideways at 0.3 m/s: 4.5 m off at the end.
  PathProgressObserver observer(0.05, false);
  feed(observer, 20.0, [](double t) { return Pose2{t, t < 5.0 ? 0.0 : 0.3 * (t - 5.0), 0.0}; });
  ASSERT_TRUE(observer.problem().has_value());
  EXPECT_NE(observer.problem()->find("the robot ended far from its path: its final position "
                                     "error 4.5 m is above 2 m"),
            std::string::npos)
      << *observer.problem();
}

TEST(PathProgress, ARobotAwayFromItsPathLongerThanTwoSecondsFails) {
  // 3 m off between t = 5 s and t = 5 s + away, back on the line after.
  const auto excursion = [](double away) {
    return [away](double t) { return Pose2{t, t >= 5.0 && t < 5.0 + away ? 3.0 : 0.0, 0.0}; };
  };
  PathProgressObserver brief(0.05, false);
  feed(brief, 20.0, excursion(1.5));
  EXPECT_EQ(brief.problem(), std::nullopt);  // 1.5 s: a push it recovers from
  PathProgressObserver long_away(0.05, false);
  feed(long_away, 20.0, excursion(3.0));
  ASSERT_TRUE(long_away.problem().has_value());
  EXPECT_NE(long_away.problem()->find("the robot left its path for 3 s"), std::string::npos)
      << *long_away.problem();
}

// Memory stays bounded: past 65,536 samples neighbours merge, so over 200,000 samples (a
// 20,000 s run) a sample stands for up to 0.4 s. A 3 s excursion 3 m off is still found
// (at least 2.6 s of it fills whole buckets), and measured no longer than it was.
TEST(PathProgress, AnExcursionIsFoundInALongRun) {
  PathProgressObserver observer(0.05, false);
  feed(observer, 20000.0, [](double t) {
    return Pose2{t, t >= 10000.0 && t < 10003.0 ? 3.0 : 0.0, 0.0};
  });
  ASSERT_TRUE(observer.problem().has_value());
  const std::string problem = *observer.problem();
  EXPECT_NE(problem.find("the robot left its path for "), std::string::npos) << problem;
  const double away = std::stod(problem.substr(problem.find(" for ") + 5));
  RecordProperty("away_s", std::to_string(away));
  EXPECT_GE(away, 2.6) << problem;
  EXPECT_LE(away, 3.0) << problem;
}

TEST(PathProgress, AScenarioThatDeclaresALargeErrorIsNotJudgedFar) {
  // A skid scenario's expect: has a min on a position error: drifting away is its point.
  PathProgressObserver observer(0.05, true);
  feed(observer, 20.0, [](double t) { return Pose2{t, t < 5.0 ? 0.0 : 0.3 * (t - 5.0), 0.0}; });
  EXPECT_EQ(observer.problem(), std::nullopt);
}

TEST(PathProgress, OnlyAMinimumOnAPositionErrorDeclaresALargeError) {
  EXPECT_TRUE(declares_large_position_error({{"rms_position_error_m", std::nullopt, 0.5}}));
  EXPECT_TRUE(declares_large_position_error({{"final_position_error_m", std::nullopt, 1.0}}));
  EXPECT_FALSE(declares_large_position_error({{"rms_position_error_m", 0.1, std::nullopt}}));
  EXPECT_FALSE(declares_large_position_error({{"max_lateral_velocity_mps", std::nullopt, 0.05}}));
}

}  // namespace
}  // namespace wmr
