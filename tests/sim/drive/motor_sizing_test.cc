// Tests size_motors: top speed and traction of the sized motors, the closed speed loop they give
// a light robot, the URDF limits, and input validation.

#include "sim/drive/motor_sizing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/drive/dc_motor.h"
#include "sim/drive/wheel_speed_driver.h"

namespace wmr {
namespace {

constexpr double kGravity = 9.81;  // [m/s^2]

// The paper robot from robots/paper_wmr/paper_wmr.urdf: 34 kg in all, r = 0.085 m, each
// drive wheel iyy = 0.08 kg m^2 about its axle (axis y), wheels at y = +-0.252 m
// (b = 0.504 m); paper limits 1.5 m/s and 1.5 rad/s, so the outer wheel runs at
// (1.5 + 1.5 * 0.252) / 0.085 = 22.09 rad/s.
MotorSizingInput paper_robot() {
  MotorSizingInput robot;
  robot.mass = 34.0;
  robot.wheel_radius = 0.085;
  robot.wheel_inertia = 0.08;
  robot.drive_wheels = 2;
  robot.max_wheel_speed = (1.5 + 1.5 * 0.504 / 2.0) / 0.085;
  robot.friction = 0.8;
  robot.dt = 0.001;
  return robot;
}

// 1 kg, r = 0.033 m, J_w = 2e-5 kg m^2, b = 0.16 m, 0.5 m/s and 2 rad/s:
// w_max = (0.5 + 2 * 0.08) / 0.033 = 20 rad/s.
MotorSizingInput small_robot() {
  MotorSizingInput robot;
  robot.mass = 1.0;
  robot.wheel_radius = 0.033;
  robot.wheel_inertia = 2e-5;
  robot.drive_wheels = 2;
  robot.max_wheel_speed = (0.5 + 2.0 * 0.16 / 2.0) / 0.033;
  robot.friction = 0.8;
  robot.dt = 0.001;
  return robot;
}

double traction_torque(const MotorSizingInput& robot) {  // mu m g r / n [N m]
  return robot.friction * robot.mass * kGravity * robot.wheel_radius / robot.drive_wheels;
}

double peak_torque(const MotorConfig& motors) {  // N k_t I_max [N m]
  return motors.gear_ratio * motors.torque_constant * motors.current_limit;
}

// Paper robot: w_nl = 1.35 * 22.09 = 29.8 rad/s >= 22.09; tau_pk = 0.9 * 11.34 = 10.2 N m
// <= mu m g r / 2 = 0.8 * 34 * 9.81 * 0.085 / 2 = 11.34 N m (header, worked through).
// Both are exact products of the rules, so 1e-9 relative is round-off only.
TEST(MotorSizingTest, PaperRobotReachesItsTopSpeedWithinTraction) {
  const MotorSizingInput robot = paper_robot();
  const MotorConfig motors = size_motors(robot);
  RecordProperty("gear_ratio", std::to_string(motors.gear_ratio));
  RecordProperty("current_limit", std::to_string(motors.current_limit));
  RecordProperty("kp", std::to_string(motors.driver_kp));
  RecordProperty("ki", std::to_string(motors.driver_ki));
  EXPECT_NEAR(no_load_wheel_speed(motors), 1.35 * robot.max_wheel_speed, 1e-9 * 30.0);
  EXPECT_GE(no_load_wheel_speed(motors), robot.max_wheel_speed);
  EXPECT_LE(peak_torque(motors), traction_torque(robot));
  EXPECT_NEAR(peak_torque(motors), 0.9 * traction_torque(robot), 1e-9 * 10.0);
  // The full current-limited torque is still there at w_max: R I_max fits in what the
  // back-EMF k_e N w_max leaves of the supply (header rule 3: 21 % < 26 %).
  const DcMotor motor(motors);
  // k_e N w_max + R I_max = 17.8 + 5.0 = 22.8 V < 24 V.
  EXPECT_LT(motor.usable_voltage(robot.max_wheel_speed).second, motors.supply_voltage);
  // The rotor: a 5 ms mechanical time constant J_r R / (k_t k_e).
  EXPECT_NEAR(motors.rotor_inertia * motors.resistance /
                  (motors.torque_constant * motors.back_emf_constant),
              0.005, 1e-12);
  // The closed-loop time constant J_eff / (B + kp N k_t / R) is the 20 ms target
  // (header rule 5; T_ol = 0.128 s does not bind), J_eff = J_w + N^2 J_r + m r^2 / n.
  const double loaded = robot.wheel_inertia +
                        motors.gear_ratio * motors.gear_ratio * motors.rotor_inertia +
                        robot.mass * 0.085 * 0.085 / 2.0;
  const double closed_loop =
      loaded / (motor.speed_damping() + motors.driver_kp * motor.torque_per_volt());
  EXPECT_NEAR(closed_loop, 0.02, 1e-9);
  EXPECT_NEAR(motors.driver_ki / motors.driver_kp, motor.speed_damping() / loaded, 1e-9)
      << "the PI zero sits on the open-loop pole";
}

// One wheel of the small robot, loaded by half the robot: J_eff = 2e-5 + 1 * 0.033^2 / 2
// = 5.645e-4 kg m^2, stepped explicitly at dt = 1 ms with the driver fed the usable
// window and the back-EMF feed-forward (as PhysicsPlant drives it). A step to w_max =
// 20 rad/s is current limited at tau_pk / J_eff = 0.1165 / 5.645e-4 = 206 rad/s^2, so 90 %
// (18 rad/s) takes at least 18 / 206 = 0.087 s; the bound is 0.1 s. The speed must rise
// without changing sign and settle without ringing: at most one reversal of the
// step-to-step change (the overshoot peak) and under 5 % overshoot.
TEST(MotorSizingTest, SmallRobotWheelFollowsAStepWithoutChatter) {
  const MotorSizingInput robot = small_robot();
  const MotorConfig motors = size_motors(robot);
  const double r = robot.wheel_radius;
  EXPECT_GE(no_load_wheel_speed(motors), 1.3 * robot.max_wheel_speed) << "margin for load";
  EXPECT_LE(peak_torque(motors), traction_torque(robot));

  DcMotor motor(motors);
  WheelSpeedDriver driver(motors.driver_kp, motors.driver_ki, motors.supply_voltage,
                          1.0 / motors.driver_rate, motors.back_emf_constant * motors.gear_ratio);
  const double loaded = robot.wheel_inertia + robot.mass * r * r / 2.0;
  const double dt = 0.001, target = robot.max_wheel_speed;
  double speed = 0.0, previous_change = 0.0, peak = 0.0, time_to_90 = -1.0;
  int reversals = 0;
  for (int k = 1; k <= 300; ++k) {
    const auto [low, high] = motor.usable_voltage(speed);
    const double voltage = driver.update(target, speed, low, high);
    const double change = motor.step(voltage, speed, dt) / loaded * dt;
    speed += change;
    ASSERT_GE(speed, 0.0) << "step " << k;
    if (change * previous_change < 0.0) ++reversals;
    previous_change = change;
    peak = std::max(peak, speed);
    if (time_to_90 < 0.0 && speed >= 0.9 * target) time_to_90 = k * dt;
  }
  RecordProperty("time_to_90_percent", std::to_string(time_to_90));
  RecordProperty("peak", std::to_string(peak));
  EXPECT_GT(time_to_90, 0.0);
  EXPECT_LE(time_to_90, 0.1);
  EXPECT_LE(reversals, 1);
  EXPECT_LT(peak, 1.05 * target);
  EXPECT_NEAR(speed, target, 0.01 * target);
}

// Effort limit below the traction share: the peak torque is the effort limit itself.
// Velocity limit between w_max and 1.35 w_max: it is the no-load speed; below w_max it is
// still used (the robot cannot reach its command limits); above 1.35 w_max it is ignored.
TEST(MotorSizingTest, HonoursTheUrdfEffortAndVelocityLimits) {
  MotorSizingInput robot = paper_robot();
  robot.effort_limit = 6.0;  // [N m] < 10.2
  EXPECT_NEAR(peak_torque(size_motors(robot)), 6.0, 1e-9 * 6.0);
  robot.effort_limit = 50.0;  // above the traction share: traction rules
  EXPECT_NEAR(peak_torque(size_motors(robot)), 0.9 * traction_torque(robot), 1e-9 * 10.0);

  const double w_max = robot.max_wheel_speed;
  robot.velocity_limit = 1.1 * w_max;
  EXPECT_NEAR(no_load_wheel_speed(size_motors(robot)), 1.1 * w_max, 1e-9 * w_max);
  robot.velocity_limit = 0.8 * w_max;
  EXPECT_NEAR(no_load_wheel_speed(size_motors(robot)), 0.8 * w_max, 1e-9 * w_max);
  robot.velocity_limit = 2.0 * w_max;
  EXPECT_NEAR(no_load_wheel_speed(size_motors(robot)), 1.35 * w_max, 1e-9 * w_max);
}

// The Coulomb ramp slope tau_c / w_s stays under J_a / (8 dt), J_a = J_w + N^2 J_r the
// wheel's axle inertia with the rotor's: for the small robot (J_w = 2e-5 kg m^2, and its
// sized rotor reflected) at 1 ms the cap binds below 1 % of tau_pk (1.17e-3 N m); at
// dt = 10 us the cap is above the 1 % rule. The paper robot: 1 % of 10.21 N m against the
// cap (0.08 + 0.0082) * 0.01 / 8e-3 = 0.11 N m. Exact products, so 1e-12 relative.
TEST(MotorSizingTest, CoulombRampStaysStiffnessSafe) {
  const auto cap = [](const MotorSizingInput& robot, const MotorConfig& motors) {
    const double axle =
        robot.wheel_inertia + motors.gear_ratio * motors.gear_ratio * motors.rotor_inertia;
    return axle * DcMotor::kCoulombSmoothingSpeed / (8.0 * robot.dt);
  };
  MotorSizingInput robot = small_robot();
  const MotorConfig coarse = size_motors(robot);
  EXPECT_LT(cap(robot, coarse), 0.01 * peak_torque(coarse));
  EXPECT_NEAR(coarse.coulomb_friction, cap(robot, coarse), 1e-12 * cap(robot, coarse));
  robot.dt = 1e-5;
  const MotorConfig fine = size_motors(robot);
  EXPECT_NEAR(fine.coulomb_friction, 0.01 * peak_torque(fine), 1e-12 * 1e-3);
  const MotorConfig paper = size_motors(paper_robot());
  EXPECT_NEAR(paper.coulomb_friction, 0.01 * peak_torque(paper), 1e-12);
  EXPECT_LT(paper.coulomb_friction, cap(paper_robot(), paper));
}

void expect_rejected(const MotorSizingInput& robot, const std::string& message) {
  try {
    size_motors(robot);
    ADD_FAILURE() << "accepted; expected: " << message;
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(error.what(), message);
  }
}

TEST(MotorSizingTest, RejectsBadInputsNamingTheFieldAndValue) {
  MotorSizingInput robot = paper_robot();
  robot.mass = -1.0;
  expect_rejected(robot, "motor sizing: mass: must be finite and > 0 (got -1)");
  robot = paper_robot();
  robot.wheel_radius = 0.0;
  expect_rejected(robot, "motor sizing: wheel_radius: must be finite and > 0 (got 0)");
  robot = paper_robot();
  robot.wheel_inertia = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(robot, "motor sizing: wheel_inertia: must be finite and > 0 (got nan)");
  robot = paper_robot();
  robot.drive_wheels = 0;
  expect_rejected(robot, "motor sizing: drive_wheels: must be >= 1 (got 0)");
  robot = paper_robot();
  robot.max_wheel_speed = std::numeric_limits<double>::infinity();
  expect_rejected(robot, "motor sizing: max_wheel_speed: must be finite and > 0 (got inf)");
  robot = paper_robot();
  robot.friction = 0.0;
  expect_rejected(robot, "motor sizing: friction: must be finite and > 0 (got 0)");
  robot = paper_robot();
  robot.effort_limit = -2.0;
  expect_rejected(robot, "motor sizing: effort_limit: must be finite and > 0 (got -2)");
  robot = paper_robot();
  robot.velocity_limit = 0.0;
  expect_rejected(robot, "motor sizing: velocity_limit: must be finite and > 0 (got 0)");
  robot = paper_robot();
  robot.dt = 0.0;
  expect_rejected(robot, "motor sizing: dt: must be finite and > 0 (got 0)");
}

}  // namespace
}  // namespace wmr
