// Tests the run loop with a delayed command channel against the analytic delayed
// response of the kinematic model.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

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

/// Pure pursuit of a point far ahead on the line y = 0 reduces to its heading term: at
/// v = 0.5 m/s, w = -k theta. It records the heading it sees at each tick.
class HeadingPursuit final : public TrackingController {
 public:
  explicit HeadingPursuit(double k) : k_(k) {}
  ControllerOutput update(const ReferenceSample&, const Pose2& pose) override {
    seen.push_back(pose.theta);
    return {{0.5, -k_ * pose.theta}};
  }
  void reset() override {}
  std::string_view name() const override { return "heading_pursuit"; }
  std::vector<double> seen;

 private:
  double k_;
};

RunConfig delayed_config(double delay) {
  RunConfig config;
  config.dt = 0.001;
  config.duration = 2.0;
  config.control_period = 0.1;
  config.wheel_radius = 0.1;
  config.track_width = 0.5;
  config.feedback = FeedbackSource::kGroundTruth;
  config.communication.delay = delay;
  return config;
}

Pose2 final_pose(double delay) {
  const RunConfig config = delayed_config(delay);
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

TEST(DelayedCommandRun, OnePeriodOfDelayOfAPursuitMatchesTheDelayedRecurrence) {
  // The heading pursuit w = -k theta from theta_0 = 0.3 rad, period h = 0.1 s, k h = 0.2.
  // The kinematic model turns at the applied w for the whole period, so at the ticks
  //   no delay:    theta_{n+1} = theta_n - k h theta_n      => theta_n = theta_0 0.8^n
  //   one period:  theta_{n+1} = theta_n - k h theta_{n-1}  (theta_1 = theta_0: nothing has
  //                arrived during the first period), whose solution is
  //                theta_n = A r1^n + B r2^n, r = (1 +- sqrt(1 - 4 k h)) / 2,
  //                A + B = theta_0, A r1 + B r2 = theta_0.
  // Tolerance 1e-9: rounding only (the wheel speeds carry w exactly up to it).
  const double k = 2.0, h = 0.1, theta0 = 0.3;
  const double root = std::sqrt(1.0 - 4.0 * k * h);
  const double r1 = 0.5 * (1.0 + root), r2 = 0.5 * (1.0 - root);
  const double a = theta0 * (1.0 - r2) / (r1 - r2), b = theta0 - a;
  for (const double delay : {0.0, 0.1}) {
    const RunConfig config = delayed_config(delay);
    const DifferentialDrive drive(config.wheel_radius, config.track_width);
    auto law = std::make_unique<HeadingPursuit>(k);
    const HeadingPursuit* pursuit = law.get();
    Simulation simulation(
        config,
        std::make_unique<KinematicPlant>(drive, Pose2{0.0, 0.0, theta0}, BodyVelocity{}, config.dt),
        std::make_unique<LineTrajectory>(Pose2{}, 0.5), std::move(law));
    simulation.run({}, nullptr);
    ASSERT_EQ(pursuit->seen.size(), 20u);
    for (std::size_t n = 0; n < pursuit->seen.size(); ++n) {
      const double expected = delay == 0.0 ? theta0 * std::pow(1.0 - k * h, n)
                                           : a * std::pow(r1, n) + b * std::pow(r2, n);
      EXPECT_NEAR(pursuit->seen[n], expected, 1e-9) << "delay " << delay << " tick " << n;
    }
  }
}

}  // namespace
}  // namespace wmr
