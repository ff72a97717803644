// Tests disturbance wrenches on the physics plant against Newton's laws: a lateral push
// above the friction limit, a yaw torque, the body frame, a link's force, and the seeded
// random force's statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "sim/bullet/physics_plant.h"
#include "sim/execution/plant_factory.h"
#include "sim/io/input_error.h"
#include "sim/run/disturbance_schedule.h"
#include "sim/scenario/scenario.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using physics_test::kGravity;
using physics_test::total_mass;

const fs::path& kRobots = physics_test::robots_folder();
constexpr double kDt = 0.001;  // [s]

/// robots/mini_diff_drive: 0.984 kg, r = 0.033 m; its ball caster is frictionless, so the
/// drive wheels carry all the ground's friction.
RobotModel mini_robot() {
  return load_robot_model(
      kRobots / "mini_diff_drive/urdf/mini_diff_drive.urdf",
      RobotLoadOptions{{{"wheel_left_joint"}, {"wheel_right_joint"}}, {kRobots}});
}

PhysicsPlantConfig mini_config(double mu, std::vector<DisturbanceConfig> disturbances) {
  Scenario scenario;  // the motors a scenario without a motors: block gets
  scenario.robot = mini_robot();
  scenario.physics.dt = kDt;
  scenario.physics.ground_friction = mu;
  PhysicsPlantConfig config;
  config.robot = scenario.robot;
  config.physics = scenario.physics;
  config.motors = motors_for(scenario);
  config.disturbances = std::move(disturbances);
  return config;
}

TEST(PhysicsPlantDisturbance, LateralPushAboveFrictionChangesLateralSpeedByTheExcessImpulse) {
  // A robot at rest, wheels held at 0 rad/s, pushed sideways (world +y) by F for T at its
  // centre of mass. Once F exceeds the friction limit the drive wheels slide sideways and
  // carry mu (N_l + N_r) against the push (the ball caster is frictionless; N_l + N_r,
  // the wheels' share of the weight, is read from the state at rest, and a sideways push
  // moves load between the wheels but not off them). Newton for the centre of mass:
  // m dv/dt = F - mu (N_l + N_r), so
  //   dv_lat = (F - mu (N_l + N_r)) T / m.
  // Measured at the axle centre, hypot(v, v_lat). Tolerance 5 %: the first milliseconds,
  // before the wheels break loose, and the yaw that the push's offset from the axle makes.
  const double mu = 0.4, duration = 0.2;
  PhysicsPlant at_rest(mini_config(mu, {}));
  const double mass = total_mass(at_rest);
  const double wheel_load = at_rest.state().normal_force_l + at_rest.state().normal_force_r;
  ASSERT_GT(wheel_load, 0.5 * mass * kGravity);
  const double force = 3.0 * mu * mass * kGravity;  // well above the limit

  DisturbanceConfig push;
  push.type = DisturbanceConfig::Type::kForce;
  push.start = 0.0;
  push.duration = duration;
  push.value = {0.0, force, 0.0};
  PhysicsPlant plant(mini_config(mu, {push}));
  plant.set_wheel_speed_setpoints({0.0, 0.0});
  physics_test::run_for(plant, duration);
  const double expected = (force - mu * wheel_load) * duration / mass;
  const PlantState& s = plant.state();
  EXPECT_NEAR(std::hypot(s.v, s.v_lat), expected, 0.05 * expected);
  EXPECT_GT(s.pose.y, 0.0);
  EXPECT_NEAR(s.disturbance_force[1], force, 1e-9 * force);  // logged in the world frame
}

TEST(PhysicsPlantDisturbance, OnFrictionlessGroundForceAndTorqueAreAllThatActs) {
  // mu = 0: the ground carries no horizontal force, so a force F along world x for T gives
  // the robot's momentum F T: speed F T / m (2 %: the force acts at the base's centre of
  // mass, not the whole robot's, which turns it a little). A torque +z of the same
  // duration turns it counter-clockwise, and nothing else moves it.
  DisturbanceConfig push;
  push.duration = 0.1;
  push.value = {3.0, 0.0, 0.0};
  PhysicsPlant pushed(mini_config(0.0, {push}));
  pushed.set_joint_torques(0.0, 0.0);
  physics_test::run_for(pushed, 0.1);
  const double expected = 3.0 * 0.1 / total_mass(pushed);
  EXPECT_NEAR(std::hypot(pushed.state().v, pushed.state().v_lat), expected, 0.02 * expected);

  DisturbanceConfig twist;
  twist.type = DisturbanceConfig::Type::kTorque;
  twist.duration = 0.1;
  twist.value = {0.0, 0.0, 0.05};
  PhysicsPlant twisted(mini_config(0.0, {twist}));
  twisted.set_joint_torques(0.0, 0.0);
  physics_test::run_for(twisted, 0.1);
  EXPECT_GT(twisted.state().w, 0.1);
  EXPECT_NEAR(twisted.state().disturbance_torque[2], 0.05, 1e-12);
  EXPECT_LT(std::hypot(twisted.state().pose.x, twisted.state().pose.y), 0.01);
}

TEST(PhysicsPlantDisturbance, BodyFrameForceTurnsWithTheRobot) {
  // Facing world +y, a body-frame force along the robot's x pushes it along world +y: the
  // logged world force is F cos(pitch) (cos theta, sin theta) of its heading (to 1e-8: the
  // heading at the step's start, theta at its end; the mini robot's chassis pitches back
  // 0.023 rad on its sprung caster, and its x axis with it), and the robot moves forward.
  DisturbanceConfig push;
  push.value = {2.0, 0.0, 0.0};
  push.frame = DisturbanceConfig::Frame::kBody;
  PhysicsPlantConfig config = mini_config(0.8, {push});
  config.initial_pose = {0.0, 0.0, std::numbers::pi / 2};
  PhysicsPlant plant(config);
  plant.set_joint_torques(0.0, 0.0);  // free wheels: the push rolls it forward
  physics_test::run_for(plant, 0.3);
  const PlantState& s = plant.state();
  const double horizontal = 2.0 * std::cos(s.pitch);
  EXPECT_NEAR(s.disturbance_force[0], horizontal * std::cos(s.pose.theta), 1e-8);
  EXPECT_NEAR(s.disturbance_force[1], horizontal * std::sin(s.pose.theta), 1e-8);
  EXPECT_NEAR(s.pose.theta, std::numbers::pi / 2, 1e-3);
  EXPECT_GT(s.pose.y, 0.01);
  EXPECT_NEAR(s.pose.x, 0.0, 0.1 * s.pose.y);
}

TEST(PhysicsPlantDisturbance, UnknownLinkIsBadInput) {
  DisturbanceConfig push;
  push.value = {1.0, 0.0, 0.0};
  push.link = "no_such_link";
  EXPECT_THROW(PhysicsPlant plant(mini_config(0.8, {push})), InputError);
}

TEST(DisturbanceSchedule, ConstantForceActsFromStartForItsDuration) {
  // Steps of 1 ms starting at k dt: active for k dt in [0.5, 0.7), i.e. steps 500..699.
  DisturbanceConfig push;
  push.start = 0.5;
  push.duration = 0.2;
  push.value = {0.0, 3.0, 0.0};
  DisturbanceSchedule schedule({push}, kDt, 7);
  int active = 0;
  for (long step = 0; step < 1000; ++step) {
    schedule.update(step);
    const bool on = schedule.value(0)[1] == 3.0;
    if (on) ++active;
    EXPECT_EQ(on, step >= 500 && step < 700) << step;
  }
  EXPECT_EQ(active, 200);
}

TEST(DisturbanceSchedule, RandomForceHasItsStandardDeviationAndCorrelationTime) {
  // An Ornstein-Uhlenbeck process of stddev s and correlation time T: the sample stddev
  // over 2000 s (~2000 independent stretches of 2 T) is s to ~1.6 %, tolerance 6 %; the
  // autocorrelation at lag T is e^-1 = 0.368 to ~0.03, tolerance 0.1. An axis with
  // stddev 0 stays 0. The same seed gives the same gusts, another seed others.
  DisturbanceConfig gust;
  gust.type = DisturbanceConfig::Type::kRandomForce;
  gust.stddev = {5.0, 0.0, 2.0};
  gust.correlation_time = 0.5;
  const long steps = 2'000'000, lag = 500;
  DisturbanceSchedule schedule({gust}, kDt, 42);
  DisturbanceSchedule same({gust}, kDt, 42);
  DisturbanceSchedule other({gust}, kDt, 43);
  std::vector<double> x(static_cast<std::size_t>(steps));
  double sum2 = 0.0, z2 = 0.0;
  bool identical = true, differs = false;
  for (long k = 0; k < steps; ++k) {
    schedule.update(k);
    if (k < 1000) {
      same.update(k);
      other.update(k);
      identical = identical && same.value(0) == schedule.value(0);
      differs = differs || other.value(0)[0] != schedule.value(0)[0];
    }
    x[static_cast<std::size_t>(k)] = schedule.value(0)[0];
    sum2 += x[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(k)];
    z2 += schedule.value(0)[2] * schedule.value(0)[2];
    ASSERT_EQ(schedule.value(0)[1], 0.0);
  }
  const double variance = sum2 / steps;
  EXPECT_NEAR(std::sqrt(variance), 5.0, 0.06 * 5.0);
  EXPECT_NEAR(std::sqrt(z2 / steps), 2.0, 0.06 * 2.0);
  double lagged = 0.0;
  for (long k = 0; k + lag < steps; ++k) {
    lagged += x[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(k + lag)];
  }
  EXPECT_NEAR(lagged / static_cast<double>(steps - lag) / variance, std::exp(-1.0), 0.1);
  EXPECT_TRUE(identical);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace wmr
