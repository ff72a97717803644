// Tests the PI wheel-speed driver: anti-windup, and that the default motors reach the paper's top
// speed with margin.

#include "sim/drive/wheel_speed_driver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

// A saturating error held for 1 s: with conditional integration the integral stores
// nothing it cannot use, so the moment the error vanishes the output leaves saturation
// (without anti-windup it would hold k_i * 100 rad/s * 1 s = 1000 V, clamped to 5 V).
TEST(PhysicsWheelSpeedDriverTest, AntiWindupReleasesSaturationAtOnce) {
  WheelSpeedDriver driver(/*kp=*/1.0, /*ki=*/10.0, /*voltage_limit=*/5.0, /*period=*/0.001);
  for (int k = 0; k < 1000; ++k) EXPECT_DOUBLE_EQ(driver.update(100.0, 0.0), 5.0);
  EXPECT_LT(std::abs(driver.update(0.0, 0.0)), 5.0);
}

TEST(PhysicsWheelSpeedDriverTest, IntegralRemovesASteadyError) {
  // Plant: V = w (a motor with no inertia); PI drives e to 0 whatever k_p.
  WheelSpeedDriver driver(0.5, 20.0, 24.0, 0.001);
  double speed = 0.0;
  for (int k = 0; k < 5000; ++k) speed = driver.update(3.0, speed);
  EXPECT_NEAR(speed, 3.0, 1e-6);
}

TEST(PhysicsWheelSpeedDriverTest, RejectsANonPositivePeriod) {
  EXPECT_THROW(WheelSpeedDriver(1.0, 1.0, 1.0, 0.0), std::invalid_argument);
}

// speed_gain() against a central finite difference of update() from the same state: the
// command is affine in the measured speed while the anti-windup decision and the clamp
// stay the same, so the difference quotient equals the gain up to round-off (~1e-16 |V|
// / h = 1e-12 with h = 1e-4); the bound is 1e-9 V s/rad. Gains kp = 2, ki = 40, T = 1 ms:
// -(kp + ki T) = -2.04 when the integral advances, -2 when it is held, 0 when clamped.
TEST(PhysicsWheelSpeedDriverTest, SpeedGainMatchesAFiniteDifferenceOfUpdate) {
  struct Case {
    const char* name;
    double setpoint, measured, low, high;  // [rad/s], [V]
    double expected;                       // [V s/rad]
  };
  const Case cases[] = {
      {"integral advances", 5.0, 4.0, -24.0, 24.0, -2.04},
      // e = 10: u = 2 * 10 + 40 * 0.02 = 20.8 V leaves the 15 V window with e > 0, so z
      // is held at 10 mrad, and 20 + 0.4 = 20.4 V is still clamped to 15 V.
      {"clamped to the window", 10.0, 0.0, -15.0, 15.0, 0.0},
      // e = 1: u = 2 + 40 * 0.011 = 2.44 V leaves [-24, 2.41] with e > 0, so z is held;
      // 2 + 0.4 = 2.4 V then fits the window, unclamped.
      {"integral held", 1.0, 0.0, -24.0, 2.41, -2.0},
  };
  for (const Case& c : cases) {
    WheelSpeedDriver driver(2.0, 40.0, 24.0, 0.001);
    for (int k = 0; k < 10; ++k) driver.update(1.0, 0.0);  // z = 10 * 1 * 1 ms = 10 mrad
    const WheelSpeedDriver before = driver;
    driver.update(c.setpoint, c.measured, c.low, c.high);
    const double h = 1e-4;
    WheelSpeedDriver up = before, down = before;
    const double difference = (up.update(c.setpoint, c.measured + h, c.low, c.high) -
                               down.update(c.setpoint, c.measured - h, c.low, c.high)) /
                              (2.0 * h);
    EXPECT_NEAR(driver.speed_gain(), c.expected, 1e-12) << c.name;
    EXPECT_NEAR(driver.speed_gain(), difference, 1e-9) << c.name;
  }
}

// Paper section 3: v_max = 1.5 m/s, i.e. 1.5 / 0.085 = 17.65 rad/s at the wheel. The
// default motors (MotorConfig) must hold it, and with voltage to spare: the steady state
// needs the back-EMF k_e N w = 17.6 V plus R i for the friction torque; 24 V leaves
// > 20 % head-room for acceleration and load.
TEST(PhysicsWheelSpeedDriverTest, DefaultMotorsReachThePaperTopSpeedWithMargin) {
  const PhysicsPlantConfig config = physics_test::paper_plant_config(0.8);
  PhysicsPlant plant(config);
  const double top_wheel_speed = 1.5 / 0.085;
  plant.set_wheel_speed_setpoints({top_wheel_speed, top_wheel_speed});
  // From rest, limited by the 10 A current limit: about 4 m/s^2, so ~0.4 s to top speed.
  physics_test::run_for(plant, 1.0);
  const PlantState& s = plant.state();
  RecordProperty("v_after_1s", std::to_string(s.v));
  RecordProperty("voltage_at_top_speed", std::to_string(s.motor_voltage_l));
  EXPECT_NEAR(s.v, 1.5, 0.015);
  EXPECT_NEAR(s.wheel_w_l, top_wheel_speed, 0.01 * top_wheel_speed);
  EXPECT_LT(s.motor_voltage_l, 0.8 * config.motors.supply_voltage);
  EXPECT_LT(std::abs(s.slip_l), 0.01) << "the current limit keeps the start under traction";
}

// The same with a 20 kg payload (54 kg in all): the robot still gets there.
TEST(PhysicsWheelSpeedDriverTest, DefaultMotorsReachTopSpeedWithAPayload) {
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.8);
  config.payload = PayloadConfig{20.0, {0.05, 0.0, 0.15}, {0.3, 0.3, 0.3}};
  PhysicsPlant plant(config);
  const double top_wheel_speed = 1.5 / 0.085;
  plant.set_wheel_speed_setpoints({top_wheel_speed, top_wheel_speed});
  physics_test::run_for(plant, 1.5);
  EXPECT_NEAR(plant.state().v, 1.5, 0.015);
}

// Set-point step of 0.5 m/s with default gains: the closed loop (PI zero near the open
// loop pole) settles within 0.2 s (< 2 control periods of the paper) without large overshoot.
TEST(PhysicsWheelSpeedDriverTest, SetPointStepSettlesQuickly) {
  PhysicsPlant plant(physics_test::paper_plant_config(0.9));
  const double target = 0.5 / 0.085;
  plant.set_wheel_speed_setpoints({target, target});
  double peak = 0.0;
  for (int k = 0; k < 200; ++k) {
    plant.step();
    peak = std::max(peak, plant.state().wheel_w_l);
  }
  RecordProperty("speed_after_0_2s", std::to_string(plant.state().wheel_w_l));
  RecordProperty("peak", std::to_string(peak));
  EXPECT_NEAR(plant.state().wheel_w_l, target, 0.02 * target);
  EXPECT_LT(peak, 1.1 * target);
}

}  // namespace
}  // namespace wmr
