// PathProgressObserver: a run whose robot never followed, or never reached, its path is
// told apart from one that tracked, on a straight reference along +x at 1 m/s.
#include "sim/run/path_progress.h"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>

#include "controller/line_trajectory.h"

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
  PathProgressObserver observer(0.05);
  feed(observer, 20.0, [](double t) { return Pose2{t, -0.5 * std::exp(-t), 0.0}; });
  EXPECT_EQ(observer.problem(), std::nullopt);
}

TEST(PathProgress, ARobotThatNeverLeavesItsStartFails) {
  // The reference covers 20 m; the robot 0: under 5 % of it.
  PathProgressObserver observer(0.05);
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
  PathProgressObserver observer(0.05);
  feed(observer, 20.0, [](double t) { return Pose2{t, 1.0, 0.0}; });
  ASSERT_TRUE(observer.problem().has_value());
  EXPECT_NE(observer.problem()->find("never reached its path"), std::string::npos);
}

TEST(PathProgress, ARunTooShortToTellPasses) {
  // Still robot, but the reference moves 0.08 m (< 0.1 m); offset robot over 3 m of
  // reference travel (< 10 x its 1 m start error): neither can be judged.
  PathProgressObserver still(0.05);
  feed(
      still, 0.2,
      [](double) {
        return Pose2{0.0, 0.0, 0.0};
      },
      0.4);
  EXPECT_EQ(still.problem(), std::nullopt);
  PathProgressObserver offset(0.05);
  feed(offset, 3.0, [](double t) { return Pose2{t, 1.0, 0.0}; });
  EXPECT_EQ(offset.problem(), std::nullopt);
}

}  // namespace
}  // namespace wmr
