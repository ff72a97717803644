// Tests a fixed caster's sprung mount: its spring and damper from the weight share, the
// caster built as a body of its own on a vertical prismatic joint, and its static
// deflection and damping under the robot.

#include "sim/bullet/caster_mount.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sim/bullet/physics_plant.h"
#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/io/warning.h"
#include "sim/robot/robot_model.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using physics_test::kGravity;

const fs::path kRobots = fs::path(WMRSIM_SOURCE_DIR) / "robots";

/// robots/mini_diff_drive: 0.984 kg on two wheels and a ball caster 0.085 m behind the
/// axle ('caster_link', 0.01 kg, on 'caster_joint').
RobotModel mini_robot() {
  return load_robot_model(
      kRobots / "mini_diff_drive/urdf/mini_diff_drive.urdf",
      RobotLoadOptions{{{"wheel_left_joint"}, {"wheel_right_joint"}}, {kRobots}});
}

// A share of 10 N: k = 10 N / 3 mm = 3333.3 N/m; critical for m = 10 / 9.81 kg:
// c = 2 sqrt(k m) = 2 sqrt(3333.3 * 1.0194) = 116.58 N s/m.
TEST(CasterMount, SpringDeflectsThreeMillimetresUnderItsShareCriticallyDamped) {
  const CasterMountSpring spring = caster_mount_spring(10.0, 9.81);
  EXPECT_NEAR(spring.stiffness, 10.0 / 0.003, 1e-9);
  EXPECT_NEAR(spring.damping, 2.0 * std::sqrt(10.0 / 0.003 * 10.0 / 9.81), 1e-9);
  EXPECT_NEAR(spring.damping, 116.58, 0.01);
}

// The mini robot's caster is a link of its own: a prismatic joint named as its fixed joint,
// vertical in the root link's frame, carrying the caster's 0.01 kg (the base keeps the
// chassis's 0.9 kg), its travel limited to +-kCasterMountTravel.
TEST(CasterMount, AFixedCasterIsBuiltOnAVerticalPrismaticJoint) {
  const RobotModel robot = mini_robot();
  ASSERT_EQ(robot.fixed_casters, std::vector<std::string>{"caster_link"});
  GroundWorld world(PhysicsConfig{});
  const UrdfMultibody built(robot, std::nullopt, btTransform::getIdentity(),
                            MultibodyBuildOptions{}, world.world());
  const btMultiBody& body = built.body();
  ASSERT_EQ(body.getNumLinks(), 3);
  const std::optional<int> caster = built.link_of_joint("caster_joint");
  ASSERT_TRUE(caster.has_value());
  EXPECT_EQ(body.getLink(*caster).m_jointType, btMultibodyLink::ePrismatic);
  EXPECT_EQ(built.parent_link(*caster), -1);
  const btVector3 axis = built.joint_axis_in_base(*caster);
  EXPECT_NEAR(axis.z(), 1.0, 1e-12);
  EXPECT_NEAR(body.getLinkMass(*caster), 0.01, 1e-12);
  EXPECT_NEAR(body.getBaseMass(), 0.9, 1e-12);
  EXPECT_NEAR(built.total_mass(), 0.984, 1e-12);
  const btVector3 pivot = built.joint_pivot_in_base(*caster);
  EXPECT_NEAR(pivot.x(), -0.085, 1e-12);
  EXPECT_NEAR(pivot.z(), 0.033 - 0.025, 1e-12);
}

// Settled, the mini robot's caster carries N_c = m g x_g / x_c = 2.176 N (moments about
// the axle; physics_plant_small_robot_test), 0.098 N of it its own 0.01 kg, on a mount of
// k = (m g / 3) / 3 mm = 1072.9 N/m: it gives q = (N_c - m_c g) / k = 1.94 mm, and the
// chassis pitches back about the axle by q / 0.085 m = 0.0228 rad (which moves the COM,
// 1 cm above the axle, 0.23 mm back: N_c grows by 1.2 %; bounds 3 %).
TEST(CasterMount, TheMiniRobotsCasterGivesUnderItsLoad) {
  PhysicsPlantConfig config;
  config.robot = mini_robot();
  config.physics.dt = 0.001;
  PhysicsPlant plant(config);
  // Left for 0.5 s with no wheel torque: the mount's 9 Hz settles to its static deflection.
  plant.set_joint_torques(0.0, 0.0);
  for (int i = 0; i < 500; ++i) plant.step();
  const double weight = 0.984 * kGravity;
  const double com_x = (0.9 * -0.02 + 0.01 * -0.085) / 0.984;
  const double load = weight * com_x / -0.085;
  const double stiffness = caster_mount_spring(weight / 3.0, kGravity).stiffness;
  const double deflection = (load - 0.01 * kGravity) / stiffness;
  const int caster = *plant.robot().link_of_joint("caster_joint");
  const double q = plant.robot().body().getJointPos(caster);
  RecordProperty("deflection_mm", std::to_string(q * 1e3));
  EXPECT_NEAR(q, deflection, 0.03 * deflection);
  EXPECT_NEAR(plant.state().normal_force_caster, load, 0.03 * load);
  EXPECT_NEAR(plant.state().tilt, q / 0.085, 0.01 * q / 0.085);
}

// Damped: the four-caster robot (39 kg) with its casters 5 mm below its wheels' ground
// stands on its casters alone (each carries W / 4 = 95.6 N: q = 4.5 mm on k = (W / 6) /
// 3 mm = 21.3 kN/m, its wheels 0.5 mm up). Each mount's damper is critical for W / 6, so
// the chassis on four of them has zeta = 4 * 2 sqrt(k M / 6) / (2 sqrt(4 k M)) =
// 2 / sqrt(6) = 0.82: pushed down at 1 cm/s it sinks x1 ~ 0.1 mm and comes back up past its
// rest by exp(-pi zeta / sqrt(1 - zeta^2)) = 1.2 % of x1 (undamped springs would by 100 %,
// a zeta of 0.5 by 16 %).
TEST(CasterMount, TheMountsAreDamped) {
  const WarningHandler previous = set_warning_handler([](const std::string&) {});
  RobotLoadOptions options;
  options.xacro_args = {{"caster_drop", "0.005"}};
  PhysicsPlantConfig config = physics_test::paper_plant_config(0.8);
  config.robot = load_robot_model(
      WMRSIM_SOURCE_DIR "/tests/data/robots/casters/four_caster_bot.urdf.xacro", options);
  PhysicsPlant plant(config);
  set_warning_handler(previous);
  EXPECT_LT(plant.state().normal_force_l + plant.state().normal_force_r, 1.0);
  plant.set_wheel_speed_setpoints({0.0, 0.0});
  btMultiBody& body = const_cast<btMultiBody&>(plant.robot().body());
  const double rest = body.getBasePos().z();
  body.setBaseVel(btVector3(0, 0, -0.01));
  double lowest = rest, rebound = -1.0;
  for (int i = 0; i < 600; ++i) {
    plant.step();
    const double z = body.getBasePos().z();
    lowest = std::min(lowest, z);
    if (z > lowest) rebound = std::max(rebound, z - rest);
  }
  const double sink = rest - lowest;
  RecordProperty("sink_mm", std::to_string(sink * 1e3));
  RecordProperty("rebound_mm", std::to_string(rebound * 1e3));
  EXPECT_GT(sink, 2e-5);
  EXPECT_LT(rebound, 0.05 * sink);
}

}  // namespace
}  // namespace wmr
