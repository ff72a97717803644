// Tests the physics plant on terrain against statics: the extra wheel torque a slope
// demands, sliding on a slope steeper than atan(mu), the pose reported on a slope, a start
// on a heightfield, and an obstacle that stops the robot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include "sim/bullet/physics_plant.h"
#include "sim/execution/plant_factory.h"
#include "sim/scenario/scenario.h"
#include "sim/world/terrain_surface.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using physics_test::kGravity;
using physics_test::total_mass;

const fs::path& kRobots = physics_test::robots_folder();
constexpr double kDt = 0.001;  // [s]

TerrainConfig slope(double angle, double uphill = 0.0) {
  TerrainConfig terrain;
  terrain.type = TerrainConfig::Type::kSlope;
  terrain.angle = angle;
  terrain.uphill = uphill;
  return terrain;
}

/// The summed joint torque of both sides [N m], averaged over the last second of 4 s
/// driving the paper robot straight at 0.5 m/s from rest on `terrain`, heading +x.
double steady_drive_torque(const TerrainConfig& terrain, double* mass) {
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.terrain = terrain;
  PhysicsPlant plant(config);
  *mass = total_mass(plant);
  const double setpoint = 0.5 / config.robot.wheel_radius;
  plant.set_wheel_speed_setpoints({setpoint, setpoint});
  physics_test::run_for(plant, 3.0);
  double sum = 0.0;
  const long steps = std::lround(1.0 / kDt);
  for (long i = 0; i < steps; ++i) {
    plant.step();
    sum += plant.state().torque_l + plant.state().torque_r;
  }
  return sum / static_cast<double>(steps);
}

TEST(PhysicsPlantTerrain, SlopeAddsWeightTimesSineTimesRadiusToTheSteadyWheelTorque) {
  // At constant speed up a slope of angle a the wheels must also lift the robot: the
  // ground's forward forces sum to m g sin(a) more than on flat ground, so the summed
  // wheel torque rises by m g sin(a) r (m: the whole robot, 34 kg; r = 0.085 m): for
  // a = 0.1745 rad (10 deg), 34 * 9.81 * 0.1736 * 0.085 = 4.92 N m. Rolling losses are the
  // same on both (cos(a) = 0.985 of the normal load changes them by 1.5 % of ~0). Tolerance
  // 3 %: the caster's rolling on the incline and the solver's compliance.
  const double angle = 0.1745;
  double mass = 0.0;
  const double flat = steady_drive_torque(TerrainConfig{}, &mass);
  const double uphill = steady_drive_torque(slope(angle), &mass);
  const double expected = mass * kGravity * std::sin(angle) * 0.085;
  EXPECT_NEAR(uphill - flat, expected, 0.03 * expected) << "flat " << flat << " uphill " << uphill;
}

/// Distance [m] the skid steer (every wheel driven and held at 0 rad/s) moves in 1 s,
/// parked heading uphill on a slope of `angle` with ground friction `mu`.
double parked_slide(double angle, double mu) {
  Scenario scenario;
  scenario.robot =
      load_robot_model(kRobots / "skid_steer/urdf/skid_steer.urdf",
                       RobotLoadOptions{{{"front_left_wheel_joint", "rear_left_wheel_joint"},
                                         {"front_right_wheel_joint", "rear_right_wheel_joint"}},
                                        {kRobots}});
  scenario.physics.dt = kDt;
  scenario.physics.ground_friction = mu;
  scenario.physics.terrain = slope(angle);
  PhysicsPlantConfig config = physics_plant_config(scenario);
  // The paper robot's motors (10 N m a wheel): strong enough to hold every wheel still
  // on these slopes (m g sin(a) r / 4 = 1.3 N m a wheel at 0.35 rad), so that only the
  // contacts can give.
  config.motors = MotorConfig{};
  PhysicsPlant plant(config);
  const Pose2 start = plant.state().pose;
  const double z0 = plant.state().z;
  plant.set_wheel_speed_setpoints({0.0, 0.0});
  physics_test::run_for(plant, 1.0);
  const PlantState& s = plant.state();
  return std::hypot(s.pose.x - start.x, s.pose.y - start.y, s.z - z0);
}

TEST(PhysicsPlantTerrain, ParkedRobotSlidesOnlyOnASlopeSteeperThanAtanMu) {
  // Every wheel held: the robot is one block on the incline, held by static friction up
  // to mu m g cos(a) against m g sin(a): it stays for tan(a) < mu and slides for
  // tan(a) > mu with acceleration g (sin a - mu cos a). mu = 0.3: atan(mu) = 0.2915 rad.
  // At 0.25 rad it holds (under 5 mm in 1 s: settling and contact creep); at 0.35 rad it
  // slides 0.5 g (sin a - mu cos a) t^2 = 0.300 m in t = 1 s (Coulomb friction on the
  // four sliding wheels; measured 0.309 m, tolerance 5 %: the wheels' small spin under
  // their motors' hold and the break-away at the start).
  const double mu = 0.3;
  const double held = parked_slide(0.25, mu);
  RecordProperty("held_m", std::to_string(held));
  EXPECT_LT(held, 0.005);
  const double angle = 0.35;
  const double expected = 0.5 * kGravity * (std::sin(angle) - mu * std::cos(angle));
  const double slid = parked_slide(angle, mu);
  RecordProperty("slid_m", std::to_string(slid));
  EXPECT_NEAR(slid, expected, 0.05 * expected);
}

TEST(PhysicsPlantTerrain, PoseOnASlopeIsItsGroundProjectionWithRollAndPitch) {
  // Slope a = 0.2 rising towards +x. Facing +y at (1, 2) the robot's right side is uphill:
  // roll = -a (REP-103, left side down), pitch 0, and the axle centre's ground point is at
  // z = tan(a) * 1. Facing +x: pitch = -a (nose up), roll 0. At t = 0, after settling
  // (later, parked across the slope, its caster swivels downhill and it creeps: physics).
  // Tolerance: 2 mm and 0.005 rad of the soft contacts' sinking and the settling.
  const double a = 0.2;
  for (const double heading : {std::numbers::pi / 2, 0.0}) {
    PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
    config.physics.terrain = slope(a);
    config.initial_pose = {1.0, 2.0, heading};
    PhysicsPlant plant(config);
    const PlantState& s = plant.state();
    EXPECT_NEAR(s.pose.x, 1.0, 2e-3);
    EXPECT_NEAR(s.pose.y, 2.0, 2e-3);
    EXPECT_NEAR(s.pose.theta, heading, 5e-3);
    EXPECT_NEAR(s.z, std::tan(a) * s.pose.x, 2e-3);
    EXPECT_NEAR(s.roll, heading == 0.0 ? 0.0 : -a, 5e-3);
    EXPECT_NEAR(s.pitch, heading == 0.0 ? -a : 0.0, 5e-3);
  }
}

TEST(PhysicsPlantTerrain, StartsRestingOnAHeightfieldAndDrivesOverIt) {
  // Bumps of 3 cm on a 10 m square: h = 0.015 (1 - cos(2 pi x / 1.25)) (1 - cos(...y)) / 2.
  // The robot starts above the highest point under it and settles before t = 0: its axle
  // ground point then lies on the terrain (within 1 cm: the wheels touch beside the axle
  // centre's point), and it drives 1 m over the bumps without tipping.
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.terrain = physics_test::cosine_bumps(201, 0.015);
  config.initial_pose = {0.3, 0.4, 0.3};
  PhysicsPlant plant(config);
  const PlantState& s = plant.state();
  EXPECT_NEAR(s.z, terrain_height(config.physics.terrain, s.pose.x, s.pose.y), 0.01);
  EXPECT_NEAR(s.pose.x, 0.3, 2e-3);
  const double setpoint = 0.5 / config.robot.wheel_radius;
  plant.set_wheel_speed_setpoints({setpoint, setpoint});
  double max_tilt = 0.0;
  for (int i = 0; i < 2000; ++i) {
    plant.step();
    max_tilt = std::max(max_tilt, plant.state().tilt);
  }
  EXPECT_GT(std::hypot(s.pose.x - 0.3, s.pose.y - 0.4), 0.8);
  EXPECT_LT(max_tilt, 0.2);
}

TEST(PhysicsPlantTerrain, AWallStopsTheRobot) {
  // A 0.3 m high wall whose face is at x = 1.0: driving at it, the axle centre stops short
  // of the face by at least the wheel radius and the chassis' front (the paper chassis
  // reaches 0.35 m ahead of the axle: its caster).
  ObstacleConfig wall;
  wall.size = {0.2, 3.0, 0.3};
  wall.position = {1.1, 0.0, 0.15};
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.obstacles = {wall};
  PhysicsPlant plant(config);
  const double setpoint = 0.5 / config.robot.wheel_radius;
  plant.set_wheel_speed_setpoints({setpoint, setpoint});
  physics_test::run_for(plant, 4.0);
  EXPECT_LT(plant.state().pose.x, 1.0 - 0.085);
  EXPECT_GT(plant.state().pose.x, 0.3);  // it did drive up to the wall
}

TEST(PhysicsPlantTerrain, StartsRestingOnALowObstacleUnderIt) {
  // A 3 cm slab under the start pose: the robot starts above it and settles onto its top
  // (it started inside the box, was thrown 1.1 m up and ended ok). Its axle ground point
  // then lies on the top, z = 0.03 (within 5 mm: the wheels touch beside the axle centre's
  // point), and standing for 1 s it never rises past it by more than a centimetre.
  ObstacleConfig slab;
  slab.size = {4.0, 4.0, 0.03};
  slab.position = {-0.2, -0.1, 0.015};
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.obstacles = {slab};
  PhysicsPlant plant(config);
  EXPECT_NEAR(plant.state().z, 0.03, 0.005);
  EXPECT_NEAR(plant.state().pose.x, 0.0, 2e-3);
  EXPECT_LT(plant.state().tilt, 0.01);
  double highest = plant.state().z;
  for (int i = 0; i < 1000; ++i) {
    plant.step();
    highest = std::max(highest, plant.state().z);
  }
  EXPECT_LT(highest, 0.04);
  EXPECT_TRUE(plant.state().contact_l && plant.state().contact_r);
}

TEST(PhysicsPlantTerrain, EachObstacleGivesItsOwnFriction) {
  // All obstacles form one compound body: a contact must take the friction of the box it
  // touches. The robot stands on a slab 1 mm above the plane (the second box; the first,
  // far away, has mu 0.9) whose mu is 0.05. Traction is at most mu m g, so from rest the
  // robot covers at most mu g t^2 / 2 = 0.061 m in 0.5 s whatever its wheels do; with the
  // first box's mu it would cover over 0.15 m.
  ObstacleConfig far_box;
  far_box.size = {0.5, 0.5, 0.5};
  far_box.position = {20.0, 20.0, 0.25};
  far_box.friction = 0.9;
  ObstacleConfig slab;
  slab.size = {20.0, 20.0, 0.01};
  slab.position = {0.0, 0.0, -0.004};
  slab.friction = 0.05;
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.9);
  config.physics.obstacles = {far_box, slab};
  PhysicsPlant plant(config);
  physics_test::run_for(plant, 0.3);  // settle onto the slab
  const double x0 = plant.state().pose.x;
  const double setpoint = 0.5 / config.robot.wheel_radius;
  plant.set_wheel_speed_setpoints({setpoint, setpoint});
  physics_test::run_for(plant, 0.5);
  EXPECT_LT(plant.state().pose.x - x0, 0.5 * 0.05 * 9.81 * 0.25 + 0.005);
  EXPECT_GT(plant.state().pose.x - x0, 0.005);  // it did move: the slab is not stuck

  config.physics.obstacles[1].friction = 0.9;
  PhysicsPlant grippy(config);
  physics_test::run_for(grippy, 0.3);
  const double g0 = grippy.state().pose.x;
  grippy.set_wheel_speed_setpoints({setpoint, setpoint});
  physics_test::run_for(grippy, 0.5);
  EXPECT_GT(grippy.state().pose.x - g0, 0.15);
}

}  // namespace
}  // namespace wmr
