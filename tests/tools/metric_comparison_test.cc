// Tests the judgement of a metric against its baseline: direction, the "same" tolerance
// and absolute floors, new and missing metrics, non-finite values, regressions, and that
// every metric of sim/run/metrics.h has a judgement.
#include "tools/report/metric_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/run/metrics.h"
#include "tools/report/metric_direction.h"

namespace wmr {
namespace {

MetricChange only(const MetricTable& baseline, const MetricTable& current, double same_within) {
  const std::vector<MetricChange> changes = compare_metrics(baseline, current, same_within);
  EXPECT_EQ(changes.size(), 1u);
  return changes.at(0);
}

TEST(MetricComparison, LowerErrorIsBetterHigherIsWorseByTheRelativeChange) {
  // 0.1 -> 0.125: (0.125 - 0.1) / 0.1 = +25 %, worse for an error.
  const MetricChange worse =
      only({{"rms_position_error_m", 0.1}}, {{"rms_position_error_m", 0.125}}, 0.01);
  EXPECT_EQ(worse.verdict, MetricVerdict::kWorse);
  EXPECT_NEAR(worse.relative_change, 0.25, 1e-12);
  EXPECT_EQ(change_text(worse), "+25 %");
  // 0.2 -> 0.15: -25 %, better.
  const MetricChange better = only({{"settling_time_s", 4.0}}, {{"settling_time_s", 3.0}}, 0.01);
  EXPECT_EQ(better.verdict, MetricVerdict::kBetter);
  EXPECT_NEAR(better.relative_change, -0.25, 1e-12);
  EXPECT_EQ(change_text(better), "-25 %");
}

TEST(MetricComparison, SameWithinTheRelativeToleranceOrTheAbsoluteFloor) {
  // 1 % of 0.5 m is 5 mm: 0.504 is the same, 0.506 is worse.
  EXPECT_EQ(only({{"max_position_error_m", 0.5}}, {{"max_position_error_m", 0.504}}, 0.01).verdict,
            MetricVerdict::kSame);
  EXPECT_EQ(only({{"max_position_error_m", 0.5}}, {{"max_position_error_m", 0.506}}, 0.01).verdict,
            MetricVerdict::kWorse);
  // With a zero tolerance only the floor (0.1 mm for positions) is left.
  EXPECT_EQ(only({{"max_position_error_m", 0.5}}, {{"max_position_error_m", 0.50005}}, 0.0).verdict,
            MetricVerdict::kSame);
  // The kinematic plant's zero lateral velocity: 5e-5 m/s is under the 1e-4 floor, 1e-3
  // is a change from 0 (infinite relative change).
  EXPECT_EQ(
      only({{"max_lateral_velocity_mps", 0.0}}, {{"max_lateral_velocity_mps", 5e-5}}, 0.01).verdict,
      MetricVerdict::kSame);
  const MetricChange from_zero =
      only({{"max_lateral_velocity_mps", 0.0}}, {{"max_lateral_velocity_mps", 1e-3}}, 0.01);
  EXPECT_EQ(from_zero.verdict, MetricVerdict::kWorse);
  EXPECT_TRUE(std::isinf(from_zero.relative_change));
  EXPECT_EQ(change_text(from_zero), "from 0");
}

TEST(MetricComparison, EffortIsNeutralAndNeverARegression) {
  const MetricChange c = only({{"max_motor_current_a", 2.0}}, {{"max_motor_current_a", 4.0}}, 0.01);
  EXPECT_EQ(c.verdict, MetricVerdict::kChanged);
  EXPECT_NEAR(c.relative_change, 1.0, 1e-12);
  EXPECT_FALSE(is_regression(c, 0.0));
}

TEST(MetricComparison, NewMissingAndNonFiniteMetrics) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<MetricChange> changes = compare_metrics(
      {{"rms_position_error_m", 0.1}, {"old_metric", 1.0}, {"max_slip_ratio", nan}},
      {{"rms_position_error_m", nan}, {"new_metric", 2.0}, {"max_slip_ratio", nan}}, 0.01);
  ASSERT_EQ(changes.size(), 4u);
  EXPECT_EQ(changes[0].verdict, MetricVerdict::kWorse);  // turned NaN
  EXPECT_EQ(change_text(changes[0]), "not finite");
  EXPECT_TRUE(is_regression(changes[0], 1e6));
  EXPECT_EQ(changes[1].verdict, MetricVerdict::kNew);
  EXPECT_EQ(change_text(changes[1]), "n/a");
  EXPECT_EQ(changes[2].verdict, MetricVerdict::kSame);  // NaN both times
  EXPECT_EQ(changes[3].metric, "old_metric");
  EXPECT_EQ(changes[3].verdict, MetricVerdict::kMissing);
}

TEST(MetricComparison, RegressionOnlyBeyondTheThreshold) {
  // +25 % is a regression beyond 5 % and 24.9 %, not beyond 25 % or 30 %.
  const MetricChange c =
      only({{"rms_position_error_m", 0.1}}, {{"rms_position_error_m", 0.125}}, 0.01);
  EXPECT_TRUE(is_regression(c, 0.05));
  EXPECT_TRUE(is_regression(c, 0.249));
  EXPECT_FALSE(is_regression(c, 0.2500001));
  EXPECT_FALSE(is_regression(c, 0.30));
  const MetricChange b =
      only({{"rms_position_error_m", 0.125}}, {{"rms_position_error_m", 0.1}}, 0.01);
  EXPECT_FALSE(is_regression(b, 0.0));  // better is never a regression
}

TEST(MetricComparison, ARegressionNeedsTheRelativeChangeAndTheFloor) {
  // Each pair is worse by far more than 5 % (the relative change alone would fail it);
  // the first moves by less than its floor (metric_direction.cc), the second by more.
  struct Case {
    const char* metric;
    double baseline, noise, real;  // noise: below the floor; real: above it
  };
  for (const Case& k : {
           Case{"saturated_steps", 17.0, 18.0, 19.0},                  // 2 steps
           Case{"final_position_error_m", 0.91e-3, 1.44e-3, 1.92e-3},  // 1 mm
           Case{"rms_heading_error_rad", 1.0e-3, 1.8e-3, 2.1e-3},      // 1 mrad
           Case{"settling_time_s", 0.5, 0.58, 0.61},                   // 0.1 s
       }) {
    const MetricChange noise = only({{k.metric, k.baseline}}, {{k.metric, k.noise}}, 0.01);
    EXPECT_EQ(noise.verdict, MetricVerdict::kWorse) << k.metric;  // still reported as worse
    EXPECT_GT(noise.relative_change, 0.05) << k.metric;
    EXPECT_FALSE(is_regression(noise, 0.05)) << k.metric;
    const MetricChange real = only({{k.metric, k.baseline}}, {{k.metric, k.real}}, 0.01);
    EXPECT_TRUE(is_regression(real, 0.05)) << k.metric;
  }
}

TEST(MetricDirection, EveryMetricIsJudgedWithAPositiveFloor) {
  for (const std::string& name : metric_names()) {
    const MetricJudgement judgement = metric_judgement(name);
    EXPECT_GT(judgement.absolute_floor, 0.0) << name << " has no judgement";
    // A regression floor at least as coarse as "same"'s, for every judged metric.
    if (judgement.direction == MetricDirection::kLowerIsBetter) {
      EXPECT_GE(judgement.regression_floor, judgement.absolute_floor) << name;
    }
  }
  EXPECT_EQ(metric_judgement("max_wheel_torque_nm").direction, MetricDirection::kNeutral);
  EXPECT_EQ(metric_judgement("rms_heading_error_rad").direction, MetricDirection::kLowerIsBetter);
}

}  // namespace
}  // namespace wmr
