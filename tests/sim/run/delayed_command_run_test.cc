// Tests the run loop with a delayed command channel against the analytic delayed
// response of the kinematic model.
#include <gtest/gtest.h>

#include <memory>

#include "controller/line_trajectory.h"
#include "sim/plant/kinematic_plant.h"
#include "sim/run/simulation.h"

namespace wmr {
namespace {

/// A law that ignores the error: v = 0.5 m/s, w = 0.2 rad/s from the first tick on.
class ConstantCommand final : public TrackingController {
 public:
  ControllerOutput update(const ReferenceSample&, const Pose2&) override { return {{0.5, 0.2}}; }
  void reset() override {}
  std::string_view name() const override { return "constant"; }
};

Pose2 final_pose(double delay) {
  RunConfig config;
  config.dt = 0.001;
  config.duration = 2.0;
  config.control_period = 0.1;
  config.wheel_radius = 0.1;
  config.track_width = 0.5;
  config.feedback = FeedbackSource::kGroundTruth;
  config.communication.delay = delay;
  const DifferentialDrive drive(config.wheel_radius, config.track_width);
  Simulation simulation(
      config, std::make_unique<KinematicPlant>(drive, Pose2{}, BodyVelocity{}, config.dt),
      std::make_unique<LineTrajectory>(Pose2{}, 0.5), std::make_unique<ConstantCommand>());
  simulation.run({}, nullptr);
  return simulation.state().pose;
}

TEST(DelayedCommandRun, OnePeriodOfDelayStartsTheArcOnePeriodLate) {
  // The robot rests until the command arrives at t = d, then drives the arc v = 0.5,
  // w = 0.2 for T - d: theta = w (T - d), x = (v / w) sin(theta), y = (v / w)(1 - cos theta)
  // (the kinematic plant's Euler steps of 1 ms leave O(v w dt T) = 2e-4 m).
  constexpr double kTolerance = 5e-4;
  for (const double delay : {0.0, 0.1}) {
    const Pose2 pose = final_pose(delay);
    const double theta = 0.2 * (2.0 - delay);
    EXPECT_NEAR(pose.theta, theta, 1e-9) << delay;
    EXPECT_NEAR(pose.x, 2.5 * std::sin(theta), kTolerance) << delay;
    EXPECT_NEAR(pose.y, 2.5 * (1.0 - std::cos(theta)), kTolerance) << delay;
  }
}

}  // namespace
}  // namespace wmr
