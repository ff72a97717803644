// Tests the DC motor model's step responses against their first-order analytic solutions, alone and
// in the physics plant.

#include "sim/drive/dc_motor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

// Tolerance recipe: the brief asks for 5 %; the residuals measured are ~0.1 % (motor on a
// rigid inertia, integration error only) and ~1 % (in Bullet), so 5 % is the bound.
constexpr double kStepTolerance = 0.05;

// J w' = N k_t (V - k_e N w) / R - b w - tau_c  =>  w(t) = w_ss (1 - exp(-t / T)),
// B = N^2 k_t k_e / R + b, w_ss = (N k_t V / R - tau_c) / B, T = J / B (DcMotor header).
TEST(PhysicsDcMotorTest, VoltageStepOnARigidInertiaIsFirstOrder) {
  const MotorConfig config;
  DcMotor motor(config);
  const double inertia = 0.2;  // [kg m^2]
  const double voltage = 4.0;  // [V]: start current V / R = 8 A stays under the limit
  const double damping = motor.speed_damping();
  const double final_speed =
      (motor.torque_per_volt() * voltage - config.coulomb_friction) / damping;
  const double time_constant = inertia / damping;
  ASSERT_LT(voltage / config.resistance, config.current_limit) << "the step must stay linear";
  const double dt = 1e-4;
  double speed = 0.0;
  for (int k = 1; k <= static_cast<int>(5.0 * time_constant / dt); ++k) {
    speed += motor.step(voltage, speed, dt) / inertia * dt;
    const double t = k * dt;
    if (k % static_cast<int>(time_constant / dt) == 0) {
      const double expected = final_speed * (1.0 - std::exp(-t / time_constant));
      EXPECT_NEAR(speed, expected, kStepTolerance * expected) << "t = " << t;
    }
  }
}

// Locked rotor with inductance: L i' = V - R i  =>  i(t) = V / R (1 - exp(-t R / L)).
// DcMotor advances the current by this exact solution, so only round-off remains; the
// current limit then clips the final value.
TEST(PhysicsDcMotorTest, CurrentRisesWithTheElectricalTimeConstantAndIsLimited) {
  MotorConfig config;
  config.inductance = 1e-3;     // [H]: L / R = 2 ms
  config.current_limit = 30.0;  // [A]
  DcMotor motor(config);
  const double voltage = 10.0;  // [V]: i_ss = 20 A < 30 A
  const double tau = config.inductance / config.resistance;
  const double dt = 1e-4;
  for (int k = 1; k <= 100; ++k) {
    motor.step(voltage, 0.0, dt);
    const double expected = voltage / config.resistance * (1.0 - std::exp(-k * dt / tau));
    ASSERT_NEAR(motor.current(), expected, 1e-9 * (1.0 + expected)) << "step " << k;
  }
  DcMotor limited(config);
  for (int k = 0; k < 100; ++k) limited.step(24.0, 0.0, dt);  // i_ss = 48 A
  EXPECT_DOUBLE_EQ(limited.current(), config.current_limit);
}

TEST(PhysicsDcMotorTest, DeadBandGivesNoVoltageBelowItAndPassesLargerOnes) {
  // dead_band 1.5 V: a command of 1.4 V gives 0 V, no current and, at rest, no torque (the
  // Coulomb term is 0 at w = 0); 2 V passes whole: i = 2 / R = 4 A, tau = N k_t i = 4 N m,
  // exactly as without a dead band; -1.4 V is as dead as +1.4 V.
  MotorConfig config;
  config.dead_band = 1.5;
  DcMotor motor(config);
  EXPECT_EQ(motor.step(1.4, 0.0, 0.001), 0.0);
  EXPECT_EQ(motor.voltage(), 0.0);
  EXPECT_EQ(motor.current(), 0.0);
  EXPECT_EQ(motor.torque_voltage_slope(), 0.0);
  EXPECT_EQ(motor.step(-1.4, 0.0, 0.001), 0.0);
  DcMotor plain{MotorConfig{}};
  EXPECT_EQ(motor.step(2.0, 0.0, 0.001), plain.step(2.0, 0.0, 0.001));
  EXPECT_NEAR(motor.current(), 2.0 / config.resistance, 1e-12);
  EXPECT_NEAR(motor.step(2.0, 0.0, 0.001),
              config.gear_ratio * config.torque_constant * 2.0 / config.resistance, 1e-12);
}

TEST(PhysicsDcMotorTest, RejectsInvalidParametersNamingTheField) {
  MotorConfig config;
  config.resistance = -1.0;
  EXPECT_THROW(
      {
        try {
          DcMotor motor(config);
        } catch (const std::invalid_argument& error) {
          EXPECT_STREQ(error.what(), "motors.resistance: must be > 0 (got -1)");
          throw;
        }
      },
      std::invalid_argument);
}

// The slopes are those of a central finite difference of step() from the same state:
// tau(V, w) is affine in V and w away from the clamps and the Coulomb ramp's corners, so
// (tau(w + h) - tau(w - h)) / 2h equals the slope up to round-off, ~1e-16 |tau| / h; with
// h = 1e-4 (inside the ramp's 0.01 rad/s) the bound 1e-8 N m s/rad is ~100x above that.
struct SlopeCase {
  const char* name;
  double inductance;  // [H]
  double voltage;     // commanded [V]
  double speed;       // wheel speed [rad/s]
};

double torque_after_step(DcMotor motor, double voltage, double speed, double dt) {
  return motor.step(voltage, speed, dt);  // motor taken by value: the state is copied
}

TEST(PhysicsDcMotorTest, SlopesMatchAFiniteDifferenceOfStep) {
  const double dt = 1e-3, h = 1e-4;
  const SlopeCase cases[] = {
      {"static current", 0.0, 6.0, 3.0},
      {"inductive, L / R = 2 ms", 1e-3, 6.0, 3.0},
      {"inside the Coulomb ramp", 1e-3, 2.0, 0.004},
      {"current limited (i_ss = 39 A)", 0.0, 20.0, 0.5},
      {"voltage clamped to the supply (i = 8 A)", 0.0, 30.0, 20.0},
  };
  for (const SlopeCase& c : cases) {
    MotorConfig config;
    config.inductance = c.inductance;
    DcMotor motor(config);
    for (int k = 0; k < 5; ++k) motor.step(c.voltage, c.speed, dt);  // a current to carry
    const DcMotor before = motor;
    motor.step(c.voltage, c.speed, dt);
    const double by_speed = (torque_after_step(before, c.voltage, c.speed + h, dt) -
                             torque_after_step(before, c.voltage, c.speed - h, dt)) /
                            (2.0 * h);
    const double by_voltage = (torque_after_step(before, c.voltage + h, c.speed, dt) -
                               torque_after_step(before, c.voltage - h, c.speed, dt)) /
                              (2.0 * h);
    EXPECT_NEAR(motor.torque_speed_slope(), by_speed, 1e-8) << c.name;
    EXPECT_NEAR(motor.torque_voltage_slope(), by_voltage, 1e-8) << c.name;
    EXPECT_LE(motor.torque_speed_slope(), 0.0) << c.name;
  }
}

// The closed forms for the default motor (N = 20, k_t = k_e = 0.05, R = 0.5, b = 0.01,
// tau_c = 0.1): L = 0 gives d tau / d w = -N^2 k_t k_e / R - b = -2 - 0.01 = -2.01 and
// d tau / d V = N k_t / R = 2; in the Coulomb ramp the slope adds -0.1 / 0.01 = -10; with
// L = 1 mH and dt = 1 ms, 1 - decay = 1 - exp(-0.5) = 0.3935; when the current limit
// holds only the friction is left, -0.01. Exact up to round-off (1e-12).
TEST(PhysicsDcMotorTest, SlopesHaveTheirClosedForms) {
  MotorConfig config;
  DcMotor motor(config);
  motor.step(4.0, 5.0, 1e-3);  // i = (4 - 5) / 0.5 = -2 A: inside the limit
  EXPECT_NEAR(motor.torque_speed_slope(), -2.01, 1e-12);
  EXPECT_NEAR(motor.torque_voltage_slope(), 2.0, 1e-12);
  motor.step(0.0, 0.005, 1e-3);
  EXPECT_NEAR(motor.torque_speed_slope(), -12.01, 1e-12);
  motor.step(24.0, 0.0, 1e-3);  // 48 A wanted, 10 A given
  EXPECT_NEAR(motor.torque_speed_slope(), -10.01, 1e-12) << "ramp and viscous only";
  EXPECT_EQ(motor.torque_voltage_slope(), 0.0);
  config.inductance = 1e-3;
  DcMotor inductive(config);
  inductive.step(4.0, 5.0, 1e-3);
  const double share = 1.0 - std::exp(-0.5);
  EXPECT_NEAR(inductive.torque_speed_slope(), -2.0 * share - 0.01, 1e-12);
  EXPECT_NEAR(inductive.torque_voltage_slope(), 2.0 * share, 1e-12);
}

// The same voltage step on both motors of the robot standing on mu = 0.9 ground. Rolling
// straight without slip (v = r w), kinetic energy m v^2 / 2 + 2 I_w w^2 / 2 means each
// motor drives J = I_w + m r^2 / 2 = 0.08 + 34 * 0.085^2 / 2 = 0.2028 kg m^2 (the caster
// wheel adds I_c (r / r_c)^2 / 2 = 0.0004). 4 V keeps the start current (8 A) under the
// limit and the start force (~28 N per wheel) far under the traction limit (~84 N).
TEST(PhysicsDcMotorTest, VoltageStepOfTheRobotMatchesTheFirstOrderSolution) {
  const PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  PhysicsPlant plant(config);
  const DcMotor reference(config.motors);
  const double r = 0.085, mass = 34.0, wheel_inertia = 0.08, caster_share = 0.00036;
  const double inertia = wheel_inertia + mass * r * r / 2.0 + caster_share;
  const double voltage = 4.0;
  const double damping = reference.speed_damping();
  const double final_speed =
      (reference.torque_per_volt() * voltage - config.motors.coulomb_friction) / damping;
  const double time_constant = inertia / damping;
  plant.set_motor_voltages(voltage, voltage);
  const long steps_per_constant = std::lround(time_constant / plant.dt());
  for (int n = 1; n <= 4; ++n) {
    for (long k = 0; k < steps_per_constant; ++k) plant.step();
    const double expected = final_speed * (1.0 - std::exp(-plant.time() / time_constant));
    const PlantState& s = plant.state();
    EXPECT_NEAR(s.wheel_w_l, expected, kStepTolerance * expected) << "t = " << plant.time();
    EXPECT_NEAR(s.wheel_w_r, expected, kStepTolerance * expected) << "t = " << plant.time();
    RecordProperty("wheel_speed_at_" + std::to_string(n) + "T", std::to_string(s.wheel_w_l));
    RecordProperty("expected_at_" + std::to_string(n) + "T", std::to_string(expected));
  }
  EXPECT_NEAR(plant.state().motor_voltage_l, voltage, 1e-12);
  EXPECT_GT(plant.state().motor_current_l, 0.0);
}

}  // namespace
}  // namespace wmr
