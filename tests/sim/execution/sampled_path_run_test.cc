// Tests closed-loop runs on a path brought as samples: the paper's circle sampled at
// 10 Hz into a CSV file tracks like the analytic circle it was sampled from.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "controller/angle.h"
#include "sim/execution/run_execution.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios";

// What the spline of a circle sampled at h = 0.1 s gets wrong, and what that costs the
// closed loop (derivation in CircleFromACsvTracksLikeTheAnalyticCircle):
constexpr double kTrackingTolerance = 1e-3;  // [m] and [rad]

/// The shipped CSV circle scenario, and the same scenario on the analytic circle
/// scenarios/paths/circle_10hz.csv was sampled from (tools/dev/make_circle_csv.py: 1 m/s,
/// 1 rad/s from the origin heading +x).
struct CirclePair {
  Scenario sampled;
  Scenario analytic;
};
CirclePair circle_pair(const ScenarioLoadOptions& options) {
  CirclePair pair{load_scenario(kScenarios / "csv_circle.yaml", options), {}};
  pair.analytic = pair.sampled;
  TrajectoryConfig& circle = pair.analytic.trajectory;
  circle.type = "circle";
  circle.start = {0.0, 0.0, 0.0};
  circle.parameters = PathParameters();
  circle.parameters.set("speed", 1.0);
  circle.parameters.set("angular_speed", 1.0);
  return pair;
}

void expect_same_tracking(const RunOutcome& sampled, const RunOutcome& analytic) {
  ASSERT_EQ(sampled.result.status, RunStatus::kOk);
  ASSERT_EQ(analytic.result.status, RunStatus::kOk);
  EXPECT_NEAR(sampled.metrics.rms_position_error_m, analytic.metrics.rms_position_error_m,
              kTrackingTolerance);
  EXPECT_NEAR(sampled.metrics.max_position_error_m, analytic.metrics.max_position_error_m,
              kTrackingTolerance);
  EXPECT_NEAR(sampled.metrics.final_position_error_m, analytic.metrics.final_position_error_m,
              kTrackingTolerance);
  EXPECT_NEAR(sampled.metrics.rms_heading_error_rad, analytic.metrics.rms_heading_error_rad,
              kTrackingTolerance);
}

TEST(SampledPathRun, CircleFromACsvTracksLikeTheAnalyticCircle) {
  // Kinematic model with ideal pose feedback: nothing but the references differs.
  ScenarioLoadOptions options;
  options.mode_override = PlantMode::kKinematic;
  CirclePair pair = circle_pair(options);
  pair.sampled.feedback = pair.analytic.feedback = FeedbackSource::kGroundTruth;
  ASSERT_EQ(pair.sampled.trajectory.type, "csv");

  // The premise. The controller reads the reference at the control instants t_k = k h,
  // which are the samples' times. There the spline interpolates (position exact), its
  // slope is off by h^4/180 |f^(5)| = 5.6e-7 m/s (uniform-knot superconvergence) and
  // its second derivative by h^2/12 |f''''| = 8.3e-4 m/s^2, i.e. w_r by 8.3e-4 rad/s,
  // for coordinates sin t and 1 - cos t (|f^(k)| <= 1). In the first and last
  // intervals the not-a-knot ends make it larger: w_r off by 7.0e-3 rad/s and theta_r
  // by 1.8e-4 rad at t = 0 (measured). Bounds 10 % above those:
  const auto spline = make_reference_trajectory(pair.sampled.trajectory);
  const auto circle = make_reference_trajectory(pair.analytic.trajectory);
  const double h = pair.sampled.controller.period;
  for (int k = 0; k * h <= pair.sampled.duration + 1e-9; ++k) {
    const double t = k * h;
    const ReferenceSample a = spline->sample(t);
    const ReferenceSample b = circle->sample(t);
    const bool inside = t >= 1.0 && t <= pair.sampled.duration - 1.0;
    EXPECT_NEAR(std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y), 0.0, 1e-12) << t;
    EXPECT_NEAR(a.u_r, b.u_r, inside ? 6.2e-7 : 1.9e-5) << t;
    EXPECT_NEAR(wrap_angle(a.pose.theta - b.pose.theta), 0.0, inside ? 1e-6 : 2e-4) << t;
    EXPECT_NEAR(a.w_r, b.w_r, inside ? 9.2e-4 : 7.7e-3) << t;
  }

  // The consequence. A bias dw in the law's feed-forward w_r settles the heading
  // surface s2 = phi_e + arctan(u_r y_e) where the reaching law cancels it:
  // eps2 sig(s2) + h2 s2 = dw, so s2 = dw / (h2 + eps2 / 2) = 8.3e-4 / 1.5 = 5.6e-4
  // (sig(s) ~ s / 2; paper gains, all 1), which at u_r = 1 m/s is a heading error of
  // that many rad or a lateral error of that many m. Each error metric (an rms, a max
  // or a final value of the error) then moves by at most about 5.6e-4: the tolerance
  // kTrackingTolerance = 1e-3 is that with room for the larger end errors, whose
  // effect decays with the loop. Measured: rms 6.8e-6 m, max 0, final 3.5e-4 m,
  // rms heading 1.5e-4 rad apart.
  expect_same_tracking(execute_run(pair.sampled, {}), execute_run(pair.analytic, {}));
}

TEST(SampledPathRun, CircleFromACsvTracksLikeTheAnalyticCircleOnThePhysicsPlant) {
  // The shipped scenario as it is (Bullet, motors, encoder odometry): the same bias
  // argument bounds the difference. Measured: rms 5.3e-6 m, max 7.0e-5 m, final
  // 2.8e-4 m, rms heading 2.5e-5 rad apart.
  const CirclePair pair = circle_pair({});
  ASSERT_EQ(pair.sampled.mode, PlantMode::kPhysics);
  ASSERT_EQ(pair.sampled.feedback, FeedbackSource::kOdometry);
  expect_same_tracking(execute_run(pair.sampled, {}), execute_run(pair.analytic, {}));
}

}  // namespace
}  // namespace wmr
