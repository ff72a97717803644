// Tests the run metrics: MetricsAccumulator against hand-made samples (RMS, max,
// final, settling time, total variation, counts, physics maxima), the fixed name
// order, and MetricsObserver's choice of which records feed which metric.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "controller/line_trajectory.h"
#include "sim/run/metrics_accumulator.h"
#include "sim/run/metrics_observer.h"
#include "sim/run/step_record.h"

namespace wmr {
namespace {

// Sums and square roots of a few O(1) numbers: a few ulps.
constexpr double kTight = 1e-14;

TEST(MetricsAccumulator, PositionErrorRmsMaxAndFinal) {
  // Reference at the origin; truth displaced by 3-4-5 triangles, so
  // e_p = 0.5, 0.1, 0.04, 0.02 at t = 0, 0.1, 0.2, 0.3:
  //   rms = sqrt((0.25 + 0.01 + 0.0016 + 0.0004) / 4) = sqrt(0.0655),
  //   max = 0.5, final = 0.02, and with a 0.05 m tolerance the last sample above it
  //   is at t = 0.1.
  MetricsAccumulator acc(0.05);
  const Pose2 origin{0.0, 0.0, 0.0};
  acc.add_pose_sample(0.0, origin, {0.3, 0.4, 0.0}, origin);
  acc.add_pose_sample(0.1, origin, {-0.06, 0.08, 0.0}, origin);
  acc.add_pose_sample(0.2, origin, {0.0, -0.04, 0.0}, origin);
  acc.add_pose_sample(0.3, origin, {0.0, 0.02, 0.0}, origin);
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.rms_position_error_m, std::sqrt(0.0655), kTight);
  EXPECT_NEAR(m.max_position_error_m, 0.5, kTight);
  EXPECT_NEAR(m.final_position_error_m, 0.02, kTight);
  EXPECT_EQ(m.settling_time_s, 0.1);
}

TEST(MetricsAccumulator, HeadingErrorIsWrapped) {
  // theta_ref - theta = (pi - 0.1) - (-pi + 0.1) = 2 pi - 0.2 wraps to -0.2: |e| = 0.2,
  // not 6.08. Then e = 0.1: rms = sqrt((0.04 + 0.01) / 2), max 0.2, final 0.1.
  MetricsAccumulator acc(0.05);
  const double pi = std::numbers::pi;
  acc.add_pose_sample(0.0, {0, 0, pi - 0.1}, {0, 0, -pi + 0.1}, {});
  acc.add_pose_sample(0.1, {0, 0, 0.3}, {0, 0, 0.2}, {});
  const Metrics m = acc.finish();
  // pi - 0.1 and -pi + 0.1 each round once: a few ulps of pi.
  EXPECT_NEAR(m.max_heading_error_rad, 0.2, 1e-14);
  EXPECT_NEAR(m.final_heading_error_rad, 0.1, 1e-14);
  EXPECT_NEAR(m.rms_heading_error_rad, std::sqrt(0.025), 1e-14);
}

TEST(MetricsAccumulator, OdometryDriftMaxAndFinal) {
  // Drift |p_odom - p|: 5 (a 3-4-5 triangle), then 0 (odometry on the truth).
  MetricsAccumulator acc(0.05);
  acc.add_pose_sample(0.0, {}, {1.0, 1.0, 0.0}, {4.0, 5.0, 0.0});
  acc.add_pose_sample(0.1, {}, {1.0, 1.0, 0.0}, {1.0, 1.0, 0.0});
  const Metrics m = acc.finish();
  EXPECT_EQ(m.max_odometry_drift_m, 5.0);
  EXPECT_EQ(m.odometry_drift_m, 0.0);
}

TEST(MetricsAccumulator, SettlingTimeIsTheLastSampleOutsideTheTolerance) {
  // Tolerance 5 m with errors of exactly 5 (a 3-4-5 triangle, exact in binary):
  // "exceeds" is strict, so a run that stays at 5 never leaves the tolerance.
  const Pose2 origin{};
  const Pose2 on_the_edge{3.0, 4.0, 0.0};
  const Pose2 outside{6.0, 8.0, 0.0};  // e_p = 10
  {
    MetricsAccumulator acc(5.0);
    acc.add_pose_sample(0.5, origin, on_the_edge, origin);
    acc.add_pose_sample(1.0, origin, origin, origin);
    EXPECT_EQ(acc.finish().settling_time_s, 0.0);  // never outside
  }
  {
    // Outside at 0.5 and 1.5, inside at 1.0 and 2.0: it settles for good after 1.5.
    MetricsAccumulator acc(5.0);
    acc.add_pose_sample(0.5, origin, outside, origin);
    acc.add_pose_sample(1.0, origin, origin, origin);
    acc.add_pose_sample(1.5, origin, outside, origin);
    acc.add_pose_sample(2.0, origin, origin, origin);
    EXPECT_EQ(acc.finish().settling_time_s, 1.5);
  }
  {
    // Ending outside: the settling time is the end time.
    MetricsAccumulator acc(5.0);
    acc.add_pose_sample(0.5, origin, origin, origin);
    acc.add_pose_sample(3.0, origin, outside, origin);
    EXPECT_EQ(acc.finish().settling_time_s, 3.0);
  }
}

TEST(MetricsAccumulator, ControlTotalVariationAndCounts) {
  // Commands (1, 0), (1.5, -0.2), (1, 0.3), (1, 0.3):
  //   TV = (0.5 + 0.2) + (0.5 + 0.5) + 0 = 1.7; the first command has no predecessor.
  MetricsAccumulator acc(0.05);
  acc.add_command({1.0, 0.0}, false, false);
  acc.add_command({1.5, -0.2}, true, false);
  acc.add_command({1.0, 0.3}, true, true);
  acc.add_command({1.0, 0.3}, false, true);
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.control_total_variation, 1.7, kTight);
  EXPECT_EQ(m.saturated_steps, 2.0);
  EXPECT_EQ(m.guarded_denominator_steps, 2.0);
}

TEST(MetricsAccumulator, PhysicsMaximaTakeMagnitudesOfEitherWheel) {
  // Each maximum is of |.| over both wheels and every step; the largest magnitudes
  // are chosen negative on one side to show the absolute value is taken.
  MetricsAccumulator acc(0.05);
  PlantState a;
  a.v_lat = -0.3;
  a.slip_l = 0.1;
  a.slip_r = -0.4;
  a.motor_current_l = 2.0;
  a.motor_current_r = -1.0;
  a.torque_l = 0.2;
  a.torque_r = 0.1;
  PlantState b;
  b.v_lat = 0.2;
  b.slip_l = 0.3;
  b.motor_current_r = 1.5;
  b.torque_l = -0.6;
  acc.add_physics_step(0.0, a);
  acc.add_physics_step(0.001, b);
  const Metrics m = acc.finish();
  EXPECT_EQ(m.max_lateral_velocity_mps, 0.3);
  EXPECT_EQ(m.max_slip_ratio, 0.4);
  EXPECT_EQ(m.max_motor_current_a, 2.0);
  EXPECT_EQ(m.max_wheel_torque_nm, 0.6);
}

TEST(MetricsAccumulator, NoSamplesGiveZerosNotNaN) {
  const Metrics m = MetricsAccumulator(0.05).finish();
  for (const auto& [name, value] : metric_values(m)) EXPECT_EQ(value, 0.0) << name;
}

TEST(Metrics, NamesFollowTheValuesInOrder) {
  // Every field gets a distinct value, so each name can be checked against its field.
  Metrics m;
  m.rms_position_error_m = 1;
  m.max_position_error_m = 2;
  m.final_position_error_m = 3;
  m.rms_heading_error_rad = 4;
  m.max_heading_error_rad = 5;
  m.final_heading_error_rad = 6;
  m.settling_time_s = 7;
  m.max_lateral_velocity_mps = 8;
  m.max_slip_ratio = 9;
  m.odometry_drift_m = 10;
  m.max_odometry_drift_m = 11;
  m.odometry_drift_floor_m = 12;
  m.control_total_variation = 13;
  m.saturated_steps = 14;
  m.guarded_denominator_steps = 15;
  m.max_motor_current_a = 16;
  m.max_wheel_torque_nm = 17;
  const auto values = metric_values(m);
  const std::vector<std::string> expected_names = {
      "rms_position_error_m",    "max_position_error_m",     "final_position_error_m",
      "rms_heading_error_rad",   "max_heading_error_rad",    "final_heading_error_rad",
      "settling_time_s",         "max_lateral_velocity_mps", "max_slip_ratio",
      "odometry_drift_m",        "max_odometry_drift_m",     "odometry_drift_floor_m",
      "control_total_variation", "saturated_steps",          "guarded_denominator_steps",
      "max_motor_current_a",     "max_wheel_torque_nm"};
  ASSERT_EQ(values.size(), expected_names.size());
  ASSERT_EQ(metric_names().size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(values[i].first, expected_names[i]) << i;
    EXPECT_EQ(metric_names()[i], values[i].first) << i;
    EXPECT_EQ(values[i].second, static_cast<double>(i + 1)) << values[i].first;
  }
  const std::set<std::string> unique(metric_names().begin(), metric_names().end());
  EXPECT_EQ(unique.size(), metric_names().size());
}

// The time step's share of odometry drift, on a circle at v = 1 m/s, w = 1 rad/s (R = 1 m)
// from the origin heading +x. Stepped straight along each step's initial heading, the path
// is a regular polygon of side v dt and turn w dt; its first side is a chord of its
// circumcircle, whose centre is c = (v dt / 2, (v dt / 2) cot(w dt / 2)). After half a turn
// (k w dt = pi) the polygon stands at 2c while the exact arc stands at (0, 2R), so the floor
// is |2c - (0, 2R)| = hypot(v dt, v dt cot(w dt / 2) - 2R) ~ v dt: first order in dt.
TEST(MetricsAccumulator, OdometryDriftFloorIsTheStepsChordError) {
  constexpr double kPi = 3.14159265358979323846;
  double previous = 0.0;
  for (const int half_turn_steps : {400, 800}) {
    const double dt = kPi / half_turn_steps;  // [s], w = 1 rad/s
    MetricsAccumulator acc(0.05);
    PlantState s;  // pose at the origin, heading 0
    s.v = 1.0;
    s.w = 1.0;
    for (int k = 0; k <= half_turn_steps; ++k) acc.add_physics_step(k * dt, s);
    const double expected = std::hypot(dt, dt / std::tan(dt / 2.0) - 2.0);
    const double floor = acc.finish().odometry_drift_floor_m;
    EXPECT_NEAR(floor, expected, 1e-9) << dt;
    if (previous > 0.0) {
      EXPECT_NEAR(floor / previous, 0.5, 0.01);  // halves with dt
    }
    previous = floor;
  }
}

// A record of the run that a line along +x at 1 m/s drives: the reference at t is (t, 0).
StepRecord record_at(long step, double t, const ReferenceTrajectory& line,
                     const PlantState& plant) {
  StepRecord record;
  record.reset_to(step, t, &line);
  record.plant = &plant;
  return record;
}

TEST(MetricsObserver, FeedsEachMetricFromTheRightRecords) {
  // Four records: control ticks at steps 0 and 2, a physics-only step 1 and the final
  // record at step 3. Step 1 carries a wild pose, command and flags that must not
  // count (only ticks feed commands; only ticks and the final record feed poses),
  // but its lateral velocity must (every record feeds the physics maxima).
  const LineTrajectory line({0.0, 0.0, 0.0}, 1.0);
  MetricsObserver observer(0.05);

  PlantState tick0;
  tick0.pose = {0.0, -0.1, 0.0};  // e_p = 0.1
  StepRecord r0 = record_at(0, 0.0, line, tick0);
  r0.control_tick = true;
  r0.command = {1.0, 0.0};
  r0.odometry = {0.0, -0.1, 0.0};
  observer.on_step(r0);

  PlantState physics1;
  physics1.pose = {0.0, -1.0, 0.0};  // e_p = 1.0, never sampled
  physics1.v_lat = 0.7;
  StepRecord r1 = record_at(1, 0.01, line, physics1);
  r1.command = {9.0, 9.0};
  r1.saturated = true;
  r1.control.denominator_guarded = true;
  observer.on_step(r1);

  PlantState tick2;
  tick2.pose = {0.02, -0.06, 0.0};  // reference (0.02, 0): e_p = 0.06, outside 0.05
  StepRecord r2 = record_at(2, 0.02, line, tick2);
  r2.control_tick = true;
  r2.command = {1.2, 0.1};  // TV = 0.2 + 0.1
  r2.saturated = true;
  r2.odometry = {0.02, -0.06, 0.0};
  observer.on_step(r2);

  PlantState last;
  last.pose = {0.03, -0.04, 0.0};  // reference (0.03, 0): e_p = 0.04
  StepRecord r3 = record_at(3, 0.03, line, last);
  r3.final = true;
  r3.command = {5.0, 5.0};         // not a tick: no command counted
  r3.odometry = {0.03, 0.0, 0.0};  // drift 0.04
  observer.on_step(r3);

  const Metrics m = observer.finish();
  // Poses at steps 0, 2 and 3: e_p = 0.1, 0.06, 0.04; max 0.1 (not step 1's 1.0).
  // Each e_p is a hypot of rounded inputs (x_ref - x cancels to ~1e-18): 1e-12.
  EXPECT_NEAR(m.max_position_error_m, 0.1, 1e-12);
  EXPECT_NEAR(m.final_position_error_m, 0.04, 1e-12);
  EXPECT_NEAR(m.rms_position_error_m, std::sqrt((0.01 + 0.0036 + 0.0016) / 3), 1e-12);
  EXPECT_EQ(m.settling_time_s, 0.02);  // step 2's record time: its 0.06 is the last above 0.05
  EXPECT_NEAR(m.odometry_drift_m, 0.04, 1e-12);
  EXPECT_NEAR(m.max_odometry_drift_m, 0.04, 1e-12);
  // Commands at steps 0 and 2 only: TV = |1.2 - 1| + |0.1 - 0| = 0.3, one saturated.
  EXPECT_NEAR(m.control_total_variation, 0.3, kTight);
  EXPECT_EQ(m.saturated_steps, 1.0);
  EXPECT_EQ(m.guarded_denominator_steps, 0.0);
  EXPECT_EQ(m.max_lateral_velocity_mps, 0.7);
}

TEST(MetricsObserver, SettlingTimeComesFromTheRecordTime) {
  // One tick outside the tolerance at t = 0.25 (the reference is at (0.25, 0), the
  // robot 1 m beside it), then a final record on the reference at t = 0.5.
  const LineTrajectory line({0.0, 0.0, 0.0}, 1.0);
  MetricsObserver observer(0.05);
  PlantState off;
  off.pose = {0.25, 1.0, 0.0};
  StepRecord tick = record_at(25, 0.25, line, off);
  tick.control_tick = true;
  observer.on_step(tick);
  PlantState on;
  on.pose = {0.5, 0.0, 0.0};
  StepRecord last = record_at(50, 0.5, line, on);
  last.final = true;
  observer.on_step(last);
  const Metrics m = observer.finish();
  EXPECT_EQ(m.settling_time_s, 0.25);
  EXPECT_NEAR(m.final_position_error_m, 0.0, kTight);
}

}  // namespace
}  // namespace wmr
