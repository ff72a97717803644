// Tests divergence detection: non-finite state, tilt, wheel-speed chatter, and both wheels
// airborne.
#include "sim/run/divergence_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sim/plant/plant.h"

namespace wmr {
namespace {

TEST(DivergenceMonitor, NamesTheFirstNonFiniteQuantity) {
  DivergenceMonitor monitor(0.001);
  PlantState s;
  EXPECT_FALSE(monitor.check(s, 1));
  s.v_lat = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(monitor.check(s, 7).value_or(""), "step 7 (t = 0.007 s): v_lat is not finite");
}

TEST(DivergenceMonitor, TiltOverFortyFiveDegrees) {
  DivergenceMonitor monitor(0.01);
  PlantState s;
  s.tilt = 0.78;  // 44.7 degrees: still fine
  EXPECT_FALSE(monitor.check(s, 1));
  s.tilt = 0.80;
  EXPECT_EQ(monitor.check(s, 2).value_or(""),
            "step 2 (t = 0.02 s): tilt 45.8366 deg exceeds 45 deg");
}

TEST(DivergenceMonitor, BothWheelsOffTheGroundForHalfASecond) {
  // At dt = 0.01 s, 0.5 s airborne is 50 consecutive steps; a touch-down resets it.
  DivergenceMonitor monitor(0.01);
  PlantState air;
  air.contact_l = false;
  air.contact_r = false;
  PlantState ground;
  for (int k = 1; k <= 49; ++k) ASSERT_FALSE(monitor.check(air, k));
  EXPECT_FALSE(monitor.check(ground, 50));
  for (int k = 51; k <= 99; ++k) ASSERT_FALSE(monitor.check(air, k));
  EXPECT_EQ(monitor.check(air, 100).value_or(""),
            "step 100 (t = 1 s): both drive wheels off the ground for 0.5 s");
  PlantState one_wheel = air;
  one_wheel.contact_l = true;  // one wheel down is not airborne
  DivergenceMonitor other(0.01);
  for (int k = 1; k <= 100; ++k) ASSERT_FALSE(other.check(one_wheel, k));
}

// Feeds the left wheel speeds (samples 0, 1, ...; step k gets sample k) with the right
// wheel at rest; returns the first reason, or nothing.
std::optional<std::string> first_divergence(const std::vector<double>& left, double dt,
                                            bool on_the_right = false) {
  DivergenceMonitor monitor(dt);
  for (std::size_t k = 0; k < left.size(); ++k) {
    PlantState s;
    (on_the_right ? s.wheel_w_r : s.wheel_w_l) = left[k];
    if (auto why = monitor.check(s, static_cast<long>(k))) return why;
  }
  return std::nullopt;
}

// The flip seen in a run: +330, -306, +330, ... rad/s. Sample 0 gives no change, sample 1
// the first (large) change, and every later sample a reversal: the 10th reversal is sample
// 11 (-306 after +330), i.e. step 11 at t = 11 ms.
TEST(DivergenceMonitor, WheelSpeedFlippingEveryStepIsChatter) {
  std::vector<double> flips;
  for (int k = 0; k < 40; ++k) flips.push_back(k % 2 == 0 ? 330.0 : -306.0);
  EXPECT_EQ(first_divergence(flips, 0.001).value_or(""),
            "step 11 (t = 0.011 s): left wheel speed chatters: flips between +330 and -306 "
            "rad/s step to step (an unstable motor loop; lower physics.dt or the motor gains)");
}

// Exactly kChatterSteps reversals fire, one fewer does not: 17 and 23 rad/s alternating on
// the right wheel, |d| = 6 > max(1, 0.05 * 23) = 1.15. Samples 0..10 hold 9 reversals,
// sample 11 the 10th. A held sample (change 0) in between resets the count.
TEST(DivergenceMonitor, TenConsecutiveReversalsAreTheThreshold) {
  auto alternating = [](int samples) {
    std::vector<double> speeds;
    for (int k = 0; k < samples; ++k) speeds.push_back(k % 2 == 0 ? 17.0 : 23.0);
    return speeds;
  };
  EXPECT_FALSE(first_divergence(alternating(11), 0.001, true));
  std::vector<double> paused = alternating(11);  // ends on 17
  paused.push_back(17.0);
  const std::vector<double> again = alternating(11);
  paused.insert(paused.end(), again.begin(), again.end());  // 17 17 23 ...: 9 more reversals
  EXPECT_FALSE(first_divergence(paused, 0.001, true));
  EXPECT_EQ(first_divergence(alternating(12), 0.002, true).value_or(""),
            "step 11 (t = 0.022 s): right wheel speed chatters: alternates between 17 and 23 "
            "rad/s step to step (an unstable motor loop; lower physics.dt or the motor gains)");
}

// A stiff, explicitly stepped loop ringing down from 20 rad/s with the per-step pole p:
// w_k = 20 p^k, |d_k| = 20 (1 - p) |p|^(k-1). p = -0.7: |d| > 1 for k <= 10, so 10 large
// changes and 9 reversals: no chatter. p = -0.75: 13 large changes, 12 reversals: chatter.
TEST(DivergenceMonitor, RingingDownQuicklyIsNotChatterButSlowlyIs) {
  auto ringing = [](double pole) {
    std::vector<double> speeds;
    for (int k = 0; k < 100; ++k) speeds.push_back(20.0 * std::pow(pole, k));
    return speeds;
  };
  EXPECT_FALSE(first_divergence(ringing(-0.7), 0.001));
  EXPECT_TRUE(first_divergence(ringing(-0.75), 0.001));
}

// A PI step response with overshoot at 1 kHz: second order, w_ss = 10 rad/s, natural
// frequency 100 rad/s, damping 0.5 (16 % overshoot, more than a healthy driver):
// w(t) = w_ss (1 - e^(-z wn t) (cos wd t + z wn / wd sin wd t)), wd = 86.6 rad/s. Its
// acceleration w' = w_ss wn / sqrt(1 - z^2) e^(-z wn t) sin(wd t) peaks at wd t = pi / 3
// at 546 rad/s^2, 0.55 rad/s per step, and its change reverses only at the extrema,
// pi / wd = 36 ms apart.
TEST(DivergenceMonitor, DampedStepResponseIsNotChatter) {
  const double dt = 0.001, w_ss = 10.0, wn = 100.0, zeta = 0.5;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  std::vector<double> speeds;
  for (int k = 0; k < 500; ++k) {
    const double t = k * dt;
    speeds.push_back(w_ss * (1.0 - std::exp(-zeta * wn * t) *
                                       (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t))));
  }
  EXPECT_FALSE(first_divergence(speeds, dt));
}

// A wheel reversing from +20 to -20 rad/s: once in a single step (one large change), and
// as a ramp over 0.2 s. Neither alternates.
TEST(DivergenceMonitor, ASingleReversalIsNotChatter) {
  std::vector<double> jump(50, 20.0);
  jump.insert(jump.end(), 50, -20.0);
  EXPECT_FALSE(first_divergence(jump, 0.001));
  std::vector<double> ramp;
  for (int k = 0; k <= 200; ++k) ramp.push_back(20.0 - 0.2 * k);
  EXPECT_FALSE(first_divergence(ramp, 0.001));
}

// A wheel at rest with solver noise: Gaussian, sigma = 0.05 rad/s (about 50x what Bullet
// shows at rest), seeded. The changes alternate often but stay far under 1 rad/s (a
// change over 1 rad/s is a 14-sigma event for the difference of two samples).
TEST(DivergenceMonitor, NoiseAtRestIsNotChatter) {
  std::mt19937 random(42);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> speeds;
  for (int k = 0; k < 10000; ++k) speeds.push_back(noise(random));
  EXPECT_FALSE(first_divergence(speeds, 0.001));
}

// One bump at 10 rad/s: the wheel is knocked back and forth for 4 steps (-3, +4, -2,
// +1.5 rad/s, all large, 3 reversals), then settles smoothly back to 10 rad/s.
TEST(DivergenceMonitor, OneBumpIsNotChatter) {
  std::vector<double> speeds(100, 10.0);
  const double knocks[] = {-3.0, 4.0, -2.0, 1.5};
  double w = 10.0;
  for (double knock : knocks) speeds.push_back(w += knock);
  for (int k = 0; k < 100; ++k) speeds.push_back(10.0 + (w - 10.0) * std::exp(-0.1 * k));
  EXPECT_FALSE(first_divergence(speeds, 0.001));
}

}  // namespace
}  // namespace wmr
