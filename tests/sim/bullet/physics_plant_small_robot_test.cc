// Tests the physics plant on small and mesh-built robots: a 1 kg robot's wheel-speed step
// under stiff motors stays smooth, its supports carry its weight, mesh chassis collide as
// their hulls, and a skid steer drives straight on all four wheels.
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

#include "sim/bullet/caster_mount.h"
#include "sim/bullet/physics_plant.h"
#include "sim/drive/motor_sizing.h"
#include "sim/execution/plant_factory.h"
#include "sim/run/divergence_monitor.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using physics_test::kGravity;

const fs::path kRobots = fs::path(WMRSIM_SOURCE_DIR) / "robots";
const fs::path kTestWorkspace = fs::path(WMRSIM_SOURCE_DIR) / "tests/data/robots/ws";

constexpr double kDt = 0.001;  // [s]

/// robots/mini_diff_drive: 0.984 kg, r = 0.033 m, b = 0.16 m, wheels 2.0e-5 kg m^2.
RobotModel mini_robot() {
  return load_robot_model(
      kRobots / "mini_diff_drive/urdf/mini_diff_drive.urdf",
      RobotLoadOptions{{{"wheel_left_joint"}, {"wheel_right_joint"}}, {kRobots}});
}

/// robots/skid_steer: 15.2 kg, r = 0.1 m, wheels at x = +-0.15, y = +-0.18.
RobotModel skid_robot() {
  return load_robot_model(kRobots / "skid_steer/urdf/skid_steer.urdf",
                          RobotLoadOptions{{{"front_left_wheel_joint", "rear_left_wheel_joint"},
                                            {"front_right_wheel_joint", "rear_right_wheel_joint"}},
                                           {kRobots}});
}

/// The motors a scenario without a motors: block gets (plant_factory's motors_for): sized
/// from the robot, the paper's command limits (1.5 m/s, 1.5 rad/s), ground mu = 0.8.
MotorConfig sized_motors(const RobotModel& robot) {
  Scenario scenario;
  scenario.robot = robot;
  scenario.physics.dt = kDt;
  return motors_for(scenario);
}

PhysicsPlantConfig plant_config(const RobotModel& robot, const MotorConfig& motors) {
  PhysicsPlantConfig config;
  config.robot = robot;
  config.physics.dt = kDt;
  config.motors = motors;
  return config;
}

/// Forward speed of one drive wheel [rad/s].
double wheel_speed(const PhysicsPlant& plant, const DriveWheelLink& wheel) {
  return wheel.sign * plant.robot().body().getJointVel(wheel.link);
}

// --- (a), (b): a wheel-speed step on the 1 kg robot -----------------------------------

struct StepResponse {
  int sign_flips{0};          // steps where a wheel speed changed sign (both |w| > 1e-3 rad/s)
  long last_reversal{0};      // last step whose speed change reversed the one before it
                              // (both over 0.05 rad/s), 0 when none
  double settled_mean{0.0};   // mean wheel speed over the last 0.5 s [rad/s]
  double settled_worst{0.0};  // largest |w - set-point| over the last 0.5 s [rad/s]
  std::optional<std::string> diverged;  // DivergenceMonitor's reason, if it fired
};

/// Both wheels stepped from rest to `setpoint` for 2 s.
StepResponse wheel_speed_step(const MotorConfig& motors, double setpoint) {
  PhysicsPlant plant(plant_config(mini_robot(), motors));
  DivergenceMonitor monitor(kDt);
  plant.set_wheel_speed_setpoints({setpoint, setpoint});
  StepResponse out;
  const long steps = std::lround(2.0 / kDt);
  const long settled_from = std::lround(1.5 / kDt);
  double before[2] = {0.0, 0.0}, change[2] = {0.0, 0.0};
  double sum = 0.0;
  int samples = 0;
  for (long k = 1; k <= steps; ++k) {
    plant.step();
    const PlantState& s = plant.state();
    if (!out.diverged) out.diverged = monitor.check(s, k);
    const double w[2] = {s.wheel_w_l, s.wheel_w_r};
    for (int side = 0; side < 2; ++side) {
      if (w[side] * before[side] < 0.0 && std::abs(w[side]) > 1e-3 &&
          std::abs(before[side]) > 1e-3) {
        ++out.sign_flips;
      }
      const double d = w[side] - before[side];
      if (std::abs(d) > 0.05 && std::abs(change[side]) > 0.05 && d * change[side] < 0.0) {
        out.last_reversal = k;
      }
      change[side] = d;
      before[side] = w[side];
      if (k > settled_from) {
        sum += w[side];
        ++samples;
        out.settled_worst = std::max(out.settled_worst, std::abs(w[side] - setpoint));
      }
    }
  }
  out.settled_mean = sum / samples;
  return out;
}

// 15 rad/s: 0.5 m/s on the 33 mm wheels, under both motors' no-load speeds (the paper
// default's 24 rad/s, the sized motors' 30 rad/s: the URDF velocity limit).
constexpr double kStepSetpoint = 15.0;  // [rad/s]

void expect_smooth_settled_step(const StepResponse& r) {
  // A stiff motor applied explicitly on a 2e-5 kg m^2 wheel flips its speed every step
  // (-f' dt / J ~ 600 for the paper motors, physics_plant.cc); the implicit coupling
  // must leave no flip at all. The step does spin the wheels (the drive torque's reaction
  // rocks the chassis onto its caster and unloads them: slip ratio 0.96-1.0 at first),
  // and while the contacts reload the speed rings for a few steps: with the paper
  // motors the last reversal over 0.05 rad/s is at step 5, with the sized motors there
  // is none. 20 steps (20 ms, the driver's time constant) bounds that transient; chatter
  // would keep reversing.
  EXPECT_EQ(r.sign_flips, 0);
  EXPECT_LT(r.last_reversal, 20);
  EXPECT_FALSE(r.diverged) << *r.diverged;
  // Settled: the PI integral removes the steady error; over the last 0.5 s both motors
  // hold 15 rad/s to 1e-6. 0.1 % (0.015 rad/s) leaves room for contact noise.
  EXPECT_NEAR(r.settled_mean, kStepSetpoint, 1e-3 * kStepSetpoint);
  EXPECT_LT(r.settled_worst, 1e-3 * kStepSetpoint);
}

TEST(PhysicsSmallRobotTest, WheelSpeedStepWithThePaperMotorsIsSmoothAndSettles) {
  // The stiff motor on a light wheel is the point, so the paper motor's rotor stays out:
  // reflected, N^2 J_r = 0.01 kg m^2 is 500 times this wheel, and spinning it up at the
  // current limit rears the 1 kg robot onto its back (wheels and caster off the ground).
  MotorConfig paper_motors;
  paper_motors.rotor_inertia = 0.0;
  const StepResponse r = wheel_speed_step(paper_motors, kStepSetpoint);
  RecordProperty("last_reversal", static_cast<int>(r.last_reversal));
  RecordProperty("settled_mean", std::to_string(r.settled_mean));
  RecordProperty("settled_worst", std::to_string(r.settled_worst));
  expect_smooth_settled_step(r);
}

TEST(PhysicsSmallRobotTest, WheelSpeedStepWithSizedMotorsIsSmoothAndSettles) {
  const MotorConfig motors = sized_motors(mini_robot());
  // size_motors' header (the 1 kg robot): w_nl = 27 rad/s from the command limits, here
  // replaced by the URDF velocity limit 30 rad/s, which is under 1.35 w_max.
  EXPECT_NEAR(no_load_wheel_speed(motors), 30.0, 1e-9);
  const StepResponse r = wheel_speed_step(motors, kStepSetpoint);
  RecordProperty("last_reversal", static_cast<int>(r.last_reversal));
  RecordProperty("settled_mean", std::to_string(r.settled_mean));
  RecordProperty("settled_worst", std::to_string(r.settled_worst));
  expect_smooth_settled_step(r);
}

// --- (c): at rest, every support carries load ------------------------------------------

// mini_diff_drive.urdf in base_link's frame (the axle at x = 0): chassis 0.9 kg at
// x = -0.02, wheels 2 x 0.037 kg at 0, caster 0.01 kg at -0.085, so the COM is at
// x_g = (0.9 * -0.02 + 0.01 * -0.085) / 0.984 = -0.019157 m; the caster ball touches the
// ground under its centre, x_c = -0.085 m. Moments about the axle:
//   N_c = m g x_g / x_c = 2.176 N,  N_l = N_r = (m g - N_c) / 2 = 3.739 N.
constexpr double kMiniMass = 0.984;                                  // [kg]
constexpr double kMiniComX = (0.9 * -0.02 + 0.01 * -0.085) / 0.984;  // [m]
constexpr double kMiniCasterX = -0.085;                              // [m]

// Its drivers are the sized motors a scenario gets: the paper robot's, 50 times too strong
// for these wheels, make a speed loop so stiff that holding the wheels still shakes the
// chassis on its sprung caster (the caster leaves the ground within 12 steps).
TEST(PhysicsSmallRobotTest, AtRestBothWheelsAndTheCasterCarryTheWeight) {
  const RobotModel robot = mini_robot();
  PhysicsPlant plant(plant_config(robot, sized_motors(robot)));
  const double weight = kMiniMass * kGravity;
  const double caster = weight * kMiniComX / kMiniCasterX;
  const double wheel = 0.5 * (weight - caster);
  {
    // Right after construction: the plant settled the robot onto its contacts.
    const PlantState& s = plant.state();
    EXPECT_GT(s.normal_force_l, 0.0);
    EXPECT_GT(s.normal_force_r, 0.0);
    EXPECT_GT(s.normal_force_caster, 0.0);
    EXPECT_NEAR(s.normal_force_l + s.normal_force_r + s.normal_force_caster, weight, 0.01 * weight);
  }
  // Held by the drivers at zero speed for 0.5 s: the lever rule (measured to 0.01 %;
  // bounds 1 %, as for the sum).
  plant.set_wheel_speed_setpoints({0.0, 0.0});
  double n_l = 0.0, n_r = 0.0, n_c = 0.0;
  const int samples = 500;
  for (int i = 0; i < samples; ++i) {
    plant.step();
    n_l += plant.state().normal_force_l / samples;
    n_r += plant.state().normal_force_r / samples;
    n_c += plant.state().normal_force_caster / samples;
    ASSERT_GT(plant.state().normal_force_caster, 0.0) << "caster lifted at step " << i;
  }
  RecordProperty("normal_left_N", std::to_string(n_l));
  RecordProperty("normal_right_N", std::to_string(n_r));
  RecordProperty("normal_caster_N", std::to_string(n_c));
  EXPECT_NEAR(n_l + n_r + n_c, weight, 0.01 * weight);
  // The caster's 3 % (the chassis pitched back on its sprung caster, below, carries its
  // COM 0.2 mm further behind the axle: +1.1 %, measured +1.7 %).
  EXPECT_NEAR(n_c, caster, 0.03 * caster);
  EXPECT_NEAR(n_l, wheel, 0.01 * wheel);
  EXPECT_NEAR(n_r, wheel, 0.01 * wheel);
  // The caster's mount (k = (m g / 3) / 3 mm = 1072.9 N/m, caster_mount.h) gives
  // (N_c - 0.01 kg g) / k = 1.94 mm under it: the chassis pitches back about the axle by
  // 1.94 mm / 0.085 m = 0.0228 rad (bounds 5 %: the pitch itself moves N_c 1.2 %).
  const double mount = caster_mount_spring(weight / 3.0, kGravity).stiffness;
  const double pitch = (caster - 0.01 * kGravity) / mount / -kMiniCasterX;
  EXPECT_NEAR(plant.state().tilt, pitch, 0.05 * pitch);
}

// --- (d): mesh chassis collide as their convex hulls ------------------------------------

TEST(PhysicsSmallRobotTest, MeshChassisIsAConvexHullOfAtMostAHundredPoints) {
  // base.stl (mm, scale 0.001): a 180 x 130 x 50 mm plate under a 60 mm, 40 mm tall mast,
  // placed at (-0.02, 0, -0.018) from base_link, itself 0.033 m above base_footprint: in
  // the root frame x in [-0.11, 0.07], y in [-0.065, 0.065], z in [0.015, 0.105].
  PhysicsPlant plant(plant_config(mini_robot(), MotorConfig{}));
  const btMultiBody& body = plant.robot().body();
  const btMultiBodyLinkCollider* collider = body.getBaseCollider();
  ASSERT_NE(collider, nullptr);
  ASSERT_TRUE(collider->getCollisionShape()->isCompound());
  const auto* compound = static_cast<const btCompoundShape*>(collider->getCollisionShape());
  const btConvexHullShape* hull = nullptr;
  btTransform hull_in_base = btTransform::getIdentity();
  for (int i = 0; i < compound->getNumChildShapes(); ++i) {
    if (compound->getChildShape(i)->getShapeType() != CONVEX_HULL_SHAPE_PROXYTYPE) continue;
    hull = static_cast<const btConvexHullShape*>(compound->getChildShape(i));
    hull_in_base = compound->getChildTransform(i);
  }
  ASSERT_NE(hull, nullptr) << "no convex hull among the base's colliders";
  RecordProperty("hull_points", hull->getNumPoints());
  EXPECT_LE(hull->getNumPoints(), 100);
  EXPECT_GE(hull->getNumPoints(), 8);
  // Its vertices span the mesh in the root link frame. 3 mm: the simplification to 100
  // points may cut the rounded corners by a little. (Not getAabb: Bullet caches a hull's
  // local box with the margin the hull had when built, 0.04 m, not the one set after.)
  const btTransform hull_in_root = plant.robot().base_inertial_frame() * hull_in_base;
  btVector3 low(1e9, 1e9, 1e9), high(-1e9, -1e9, -1e9);
  for (int i = 0; i < hull->getNumPoints(); ++i) {
    const btVector3 p = hull_in_root * hull->getScaledPoint(i);
    low.setMin(p);
    high.setMax(p);
  }
  const btVector3 expected_low(-0.11, -0.065, 0.015), expected_high(0.07, 0.065, 0.105);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(low[axis], expected_low[axis], 0.003) << "axis " << axis;
    EXPECT_NEAR(high[axis], expected_high[axis], 0.003) << "axis " << axis;
  }
}

// tests/data/robots mesh_robot.urdf, in base_link's frame (on the axle, r = 0.04 m): the
// chassis collides as chassis_wedge.stl, whose lowest vertex (-0.06, -0.03) is 0.01 m
// above the ground, and whose centre of mass lies behind the axle: the robot rocks back
// onto that edge. Pitched nose-up by theta, a vertex (x, z) is at height
// r + x sin(theta) + z cos(theta); the hull, inflated by its collision margin m = 1 mm,
// touches when that height is m: 0.06 sin + 0.03 cos = r - m, so
//   theta = atan2(0.06, 0.03) - acos((r - m) / hypot(0.06, 0.03)) = 0.1568 rad (9.0 deg)
// (0.1749 rad without the margin). The wedge's next vertex, (-0.16, 0.01), would touch at
// 0.315 rad; a box around the mesh (corner (-0.16, -0.03)) at 0.06 rad; without a
// collider the robot falls over. Measured to 1e-5 rad; 1e-3.
TEST(PhysicsSmallRobotTest, MeshChassisRestsOnItsHullAtTheTiltItsGeometryGives) {
  const RobotModel robot =
      load_robot_model(kTestWorkspace / "src/wmr_test_description/urdf/mesh_robot.urdf",
                       RobotLoadOptions{{}, {kTestWorkspace}});
  PhysicsPlant plant(plant_config(robot, MotorConfig{}));
  plant.set_wheel_speed_setpoints({0.0, 0.0});
  physics_test::run_for(plant, 0.5);
  const double margin = MultibodyBuildOptions{}.collision_margin;
  const double theta = std::atan2(0.06, 0.03) - std::acos((0.04 - margin) / std::hypot(0.06, 0.03));
  const PlantState& s = plant.state();
  RecordProperty("tilt_rad", std::to_string(s.tilt));
  EXPECT_NEAR(s.tilt, theta, 1e-3);

  // The edge carries the rest of the weight, by moments about the wheels' contact under
  // the axle: horizontal arms x cos(theta) - z sin(theta) of the chassis COM (-0.03, 0.01,
  // 1 kg) and the sensor (0, 0.05, 0.05 kg) against the edge's (-0.06, -0.03): 5.677 N.
  // Measured to 0.01 %; 1 %.
  const auto arm = [theta](double x, double z) {
    return x * std::cos(theta) - z * std::sin(theta);
  };
  const double weight = 1.25 * kGravity;
  const double edge =
      kGravity * (1.0 * arm(-0.03, 0.01) + 0.05 * arm(0.0, 0.05)) / arm(-0.06, -0.03);
  double wheels = 0.0, other = 0.0;
  const int samples = 200;
  for (int i = 0; i < samples; ++i) {
    plant.step();
    wheels += (plant.state().normal_force_l + plant.state().normal_force_r) / samples;
    other += plant.state().normal_force_caster / samples;
  }
  RecordProperty("normal_edge_N", std::to_string(other));
  EXPECT_NEAR(wheels + other, weight, 0.01 * weight);
  EXPECT_NEAR(other, edge, 0.01 * edge);
}

// --- (e): skid steer ---------------------------------------------------------------------

struct StraightRun {
  double heading_deg{0.0};       // heading change at 2 m [deg]
  double late_heading_deg{0.0};  // heading change from t = 0.5 s to 2 m [deg]
  double lateral_m{0.0};         // sideways offset at 2 m [m]
  double max_slip{0.0};          // largest |slip ratio| of either side [-]
};

/// robots/skid_steer driven from rest to 2 m with equal set-points, ramped up to
/// `setpoint` over `ramp_s` (0: a step); every wheel's speed checked at the end.
StraightRun skid_straight(double setpoint, double ramp_s) {
  const RobotModel robot = skid_robot();
  PhysicsPlant plant(plant_config(robot, sized_motors(robot)));
  DivergenceMonitor monitor(kDt);
  StraightRun out;
  double heading_at_half_second = 0.0;
  long step = 0;
  while (plant.state().pose.x < 2.0 && plant.time() < 6.0) {
    const double ramp = ramp_s > 0.0 ? std::min(1.0, plant.time() / ramp_s) : 1.0;
    plant.set_wheel_speed_setpoints({ramp * setpoint, ramp * setpoint});
    plant.step();
    const PlantState& s = plant.state();
    const std::optional<std::string> diverged = monitor.check(s, ++step);
    EXPECT_FALSE(diverged) << *diverged;
    if (diverged) break;
    out.max_slip = std::max({out.max_slip, std::abs(s.slip_l), std::abs(s.slip_r)});
    if (step == 500) heading_at_half_second = s.pose.theta;
  }
  const PlantState& s = plant.state();
  EXPECT_GE(s.pose.x, 2.0) << "did not cover 2 m in 6 s";
  out.heading_deg = s.pose.theta * 180.0 / std::numbers::pi;
  out.late_heading_deg = (s.pose.theta - heading_at_half_second) * 180.0 / std::numbers::pi;
  out.lateral_m = s.pose.y;
  // Every joint of a side gets the side's set-point, and holds it.
  EXPECT_EQ(plant.robot().drive_wheels().size(), 4u);
  for (const DriveWheelLink& wheel : plant.robot().drive_wheels()) {
    EXPECT_NEAR(wheel_speed(plant, wheel), setpoint, 0.02 * setpoint) << "link " << wheel.link;
  }
  return out;
}

// robots/skid_steer is symmetric about its x axis, so equal set-points give it no reason
// to turn: any heading change is a contact or solver artefact. 8 rad/s = 0.8 m/s.
constexpr double kSkidSetpoint = 8.0;  // [rad/s]

TEST(PhysicsSmallRobotTest, SkidSteerWithEqualRampedSetpointsDrivesStraight) {
  // Ramped over 1 s (0.8 m/s^2, a tenth of what the sized motors can do): no wheel slips
  // (measured 0.0005) and the heading changes 0.001 deg over 2 m, its sideways offset
  // 0.03 mm; bounds 10x or more.
  const StraightRun run = skid_straight(kSkidSetpoint, 1.0);
  RecordProperty("heading_change_deg", std::to_string(run.heading_deg));
  RecordProperty("lateral_m", std::to_string(run.lateral_m));
  RecordProperty("max_slip", std::to_string(run.max_slip));
  EXPECT_LT(run.max_slip, 0.02);
  EXPECT_LT(std::abs(run.heading_deg), 0.02);
  EXPECT_LT(std::abs(run.lateral_m), 5e-4);
}

TEST(PhysicsSmallRobotTest, SkidSteerWithAnEqualSetpointStepDrivesStraight) {
  // A step to 8 rad/s spins the front wheels at first: the sized motors' torque is 90 % of
  // mu m g r / 4, but accelerating at ~6 m/s^2 moves m a h / L = 15.2 * 6.4 * 0.124 / 0.30
  // = 40 N of the front axle's 75 N onto the rear. While they spin, the rigid four-contact
  // solve splits the load unevenly between left and right, which turns the robot a little
  // (measured 0.076 deg); once they grip the heading holds (0.0008 deg from 0.5 s to 2 m).
  // Bounds: 0.5 deg at 2 m (the paper robot's straight-line test allows 0.5 deg over 5 m),
  // 0.01 deg after the spin, and the offset that 0.5 deg makes over 2 m,
  // 2 sin(0.5 deg) = 17 mm (measured 2.8 mm).
  const StraightRun run = skid_straight(kSkidSetpoint, 0.0);
  RecordProperty("heading_change_deg", std::to_string(run.heading_deg));
  RecordProperty("late_heading_change_deg", std::to_string(run.late_heading_deg));
  RecordProperty("lateral_m", std::to_string(run.lateral_m));
  EXPECT_LT(std::abs(run.heading_deg), 0.5);
  EXPECT_LT(std::abs(run.late_heading_deg), 0.01);
  EXPECT_LT(std::abs(run.lateral_m), 0.017);
}

/// Which axle stands on ground (mu 0.8) while the other stands on ice (mu 0).
enum class GrippingAxle { kFront, kRear };

class SkidSteerTractionTest : public ::testing::TestWithParam<GrippingAxle> {};

// The skid steer's wheels touch the ground at x = +-0.15 m. With the ground frictionless
// on one side of x = 0, only the other axle can push: if the robot moves, that axle's
// wheels carry torque; if the icy axle's wheels spin at the set-point, theirs do too (a
// wheel on ice turns only under its own motor, and reaches the set-point within 0.01 s:
// J = 0.004 kg m^2 against 2.7 N m). Set-point 3 rad/s = 0.3 m/s: in 0.3 s the robot
// covers about 0.08 m, short of the 0.15 m that would bring the rear wheels across
// x = 0. A pushing axle gives up to 2 x 2.7 N m / 0.1 m = 54 N against 15.2 kg, so the
// robot reaches 0.3 m/s in about 0.1 s: over 0.04 m by 0.3 s.
TEST_P(SkidSteerTractionTest, EachAxleCarriesTorque) {
  const RobotModel robot = skid_robot();
  PhysicsPlantConfig config = plant_config(robot, sized_motors(robot));
  config.physics.ground_friction = 0.0;
  const bool front_grips = GetParam() == GrippingAxle::kFront;
  config.physics.friction_patches = {front_grips ? FrictionPatch{0.0, 10.0, -10.0, 10.0, 0.8}
                                                 : FrictionPatch{-10.0, 0.0, -10.0, 10.0, 0.8}};
  PhysicsPlant plant(config);
  const double setpoint = 3.0;  // [rad/s]
  plant.set_wheel_speed_setpoints({setpoint, setpoint});
  physics_test::run_for(plant, 0.3);
  const PlantState& s = plant.state();
  RecordProperty("advance_m", std::to_string(s.pose.x));
  ASSERT_LT(s.pose.x, 0.15) << "the rear wheels left their patch: the test no longer isolates";
  EXPECT_GT(s.pose.x, 0.04);
  // Half the wheels push twice the mass the sizing assumed, so the gripping wheels spin
  // at first and the rigid contact split turns the robot a little (measured 0.36 deg with
  // the front axle gripping, 0 with the rear); 1 deg bounds that.
  EXPECT_LT(std::abs(s.pose.theta), 1.0 * std::numbers::pi / 180.0);
  int icy = 0;
  for (const DriveWheelLink& wheel : plant.robot().drive_wheels()) {
    const btVector3 pivot = plant.robot().joint_pivot_in_base(wheel.link);
    const bool front = pivot.x() > 0.0;
    if (front == front_grips) {
      // Rolling with the robot, after the PI overshoot of the slow start, where the
      // driver's integral stored the loaded wheels' lag (measured 3.14 to 3.34 rad/s at
      // 0.3 s); 15 %.
      EXPECT_NEAR(wheel_speed(plant, wheel), setpoint, 0.15 * setpoint) << "link " << wheel.link;
    } else {
      ++icy;
      // Measured within 0.05 % of the set-point; 1 %.
      EXPECT_NEAR(wheel_speed(plant, wheel), setpoint, 0.01 * setpoint) << "link " << wheel.link;
    }
  }
  EXPECT_EQ(icy, 2);
}

INSTANTIATE_TEST_SUITE_P(Axles, SkidSteerTractionTest,
                         ::testing::Values(GrippingAxle::kFront, GrippingAxle::kRear),
                         [](const ::testing::TestParamInfo<GrippingAxle>& axle) {
                           return axle.param == GrippingAxle::kFront ? "FrontOnGround"
                                                                     : "RearOnGround";
                         });

}  // namespace
}  // namespace wmr
