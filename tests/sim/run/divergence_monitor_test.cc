// Tests divergence detection: non-finite state, tilt, and both wheels airborne.
#include "sim/run/divergence_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

}  // namespace
}  // namespace wmr
