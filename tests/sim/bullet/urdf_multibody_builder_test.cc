// Tests the URDF to btMultiBody builder: mass properties, merged fixed joints, placement and input
// errors.

#include "sim/bullet/urdf_multibody_builder.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sim/bullet/ground_world.h"
#include "sim/io/input_error.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e(i, j) = m[i][j];
  }
  return e;
}

// Inertia tensor of a Bullet body about its COM, in world axes: R diag(I) R^T.
Eigen::Matrix3d world_inertia(const btMatrix3x3& rotation, const btVector3& principal) {
  const Eigen::Matrix3d r = to_eigen(rotation);
  return r * Eigen::Vector3d(principal.x(), principal.y(), principal.z()).asDiagonal() *
         r.transpose();
}

struct Totals {
  double mass;
  Eigen::Vector3d com;
  double yaw_inertia_about_axle;  // about the vertical through the base_link origin
};

Totals totals(const btMultiBody& body) {
  Totals t{body.getBaseMass(), Eigen::Vector3d::Zero(), 0.0};
  const btVector3 base = body.getBasePos();
  t.com = body.getBaseMass() * Eigen::Vector3d(base.x(), base.y(), base.z());
  const btMatrix3x3 base_rotation(body.getWorldToBaseRot().inverse());
  t.yaw_inertia_about_axle = world_inertia(base_rotation, body.getBaseInertia())(2, 2) +
                             body.getBaseMass() * (base.x() * base.x() + base.y() * base.y());
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btVector3 p = body.localPosToWorld(i, btVector3(0, 0, 0));
    const double m = body.getLinkMass(i);
    t.mass += m;
    t.com += m * Eigen::Vector3d(p.x(), p.y(), p.z());
    const btMatrix3x3 rotation(body.getWorldToBaseRot().inverse() *
                               body.getParentToLocalRot(i).inverse());
    // Links of the paper robot hang off the base (depth 1) except the caster wheel, whose
    // parent fork is aligned with the base at rest, so this rotation is exact at rest.
    t.yaw_inertia_about_axle +=
        world_inertia(rotation, body.getLinkInertia(i))(2, 2) + m * (p.x() * p.x() + p.y() * p.y());
  }
  t.com /= t.mass;
  return t;
}

// The URDF header: m = 34 kg, COM 0.14 m ahead of the axle (paper section 3), yaw inertia
// 4.89 kg m^2 about the vertical through the axle midpoint (paper's I). The robot is
// built with base_link at (0, 0, 0.085), so the axle is at height r.
TEST(PhysicsUrdfBuilderTest, PaperRobotHasThePapersMassProperties) {
  const PhysicsPlantConfig config = physics_test::paper_plant_config();
  PhysicsPlant plant(config);
  const btMultiBody& body = plant.robot().body();
  const Totals t = totals(body);
  EXPECT_NEAR(t.mass, 34.0, 1e-9);
  EXPECT_NEAR(t.com.x(), 0.14, 1e-4);
  // 1e-6: the plant settles the robot onto its contacts before t = 0, which moves it by
  // rounding-sized amounts off the symmetric placement.
  EXPECT_NEAR(t.com.y(), 0.0, 1e-6);
  EXPECT_NEAR(t.yaw_inertia_about_axle, 4.89, 0.01 * 4.89);
  ASSERT_EQ(plant.robot().drive_wheels().size(), 2u);
  const DriveWheelLink& left_wheel = plant.robot().drive_wheels()[0];
  const DriveWheelLink& right_wheel = plant.robot().drive_wheels()[1];
  ASSERT_TRUE(left_wheel.left && !right_wheel.left);
  const btVector3 left = body.localPosToWorld(left_wheel.link, btVector3(0, 0, 0));
  const btVector3 right = body.localPosToWorld(right_wheel.link, btVector3(0, 0, 0));
  EXPECT_NEAR(left.y(), 0.252, 1e-4);
  EXPECT_NEAR(right.y(), -0.252, 1e-4);
  EXPECT_NEAR(left.z(), 0.085, 1e-4);
  EXPECT_NEAR(right.z(), 0.085, 1e-4);
  EXPECT_DOUBLE_EQ(left_wheel.sign, 1.0);
}

constexpr const char* kMergedUrdf = R"(<?xml version="1.0"?>
<robot name="merge">
  <link name="a">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.4"/></inertial>
    <collision><geometry><box size="0.4 0.2 0.1"/></geometry></collision>
  </link>
  <link name="b">
    <inertial><origin xyz="0.05 0 0" rpy="0.3 0 0"/><mass value="1"/>
      <inertia ixx="0.05" ixy="0.01" ixz="0" iyy="0.06" iyz="0.005" izz="0.07"/></inertial>
  </link>
  <joint name="a_to_b" type="fixed"><parent link="a"/><child link="b"/>
    <origin xyz="0 0.2 0.1" rpy="0 0 1.5707963267948966"/></joint>
  <link name="wl"><inertial><mass value="0.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="wr"><inertial><mass value="0.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="jl" type="continuous"><parent link="a"/><child link="wl"/>
    <origin xyz="0 0.3 0"/><axis xyz="0 1 0"/></joint>
  <joint name="jr" type="continuous"><parent link="b"/><child link="wr"/>
    <origin xyz="-0.5 0 -0.1"/><axis xyz="1 0 0"/></joint>
</robot>)";

RobotModel model_from_string(const std::string& xml) {
  RobotModel robot;
  robot.source = "inline.urdf";
  robot.urdf = urdf::parseURDF(xml);
  robot.drive_joints = {{"jl"}, {"jr"}};
  robot.wheel_radius = 0.1;
  return robot;
}

// Link b is fixed to a: the base must carry m = 3 kg, the mass-weighted COM and the
// parallel-axis sum of both tensors, computed here directly from the URDF numbers:
// b's inertial frame in a = T(0, 0.2, 0.1) Rz(pi/2) T(0.05, 0, 0) Rx(0.3).
TEST(PhysicsUrdfBuilderTest, FixedJointsMergeMassComAndInertia) {
  const RobotModel robot = model_from_string(kMergedUrdf);
  ASSERT_TRUE(robot.urdf);
  GroundWorld world(PhysicsConfig{});
  const UrdfMultibody built(robot, std::nullopt, btTransform::getIdentity(),
                            MultibodyBuildOptions{}, world.world());
  const Eigen::Vector3d com_a(0.1, 0, 0);
  const Eigen::Matrix3d inertia_a = Eigen::Vector3d(0.2, 0.3, 0.4).asDiagonal();
  const Eigen::Matrix3d rotation_b =
      (Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d com_b =
      Eigen::Vector3d(0, 0.2, 0.1) +
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
          Eigen::Vector3d(0.05, 0, 0);
  Eigen::Matrix3d local_b;
  local_b << 0.05, 0.01, 0, 0.01, 0.06, 0.005, 0, 0.005, 0.07;
  const Eigen::Vector3d com = (2.0 * com_a + 1.0 * com_b) / 3.0;
  const auto shift = [](double m, const Eigen::Vector3d& p) {
    return Eigen::Matrix3d(m * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose()));
  };
  const Eigen::Matrix3d expected = inertia_a + shift(2.0, com_a - com) +
                                   rotation_b * local_b * rotation_b.transpose() +
                                   shift(1.0, com_b - com);

  const btMultiBody& body = built.body();
  EXPECT_NEAR(body.getBaseMass(), 3.0, 1e-12);
  const btVector3 origin = built.base_inertial_frame().getOrigin();
  EXPECT_NEAR((Eigen::Vector3d(origin.x(), origin.y(), origin.z()) - com).norm(), 0.0, 1e-12);
  const Eigen::Matrix3d actual =
      world_inertia(built.base_inertial_frame().getBasis(), body.getBaseInertia());
  EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-12) << "actual\n"
                                                      << actual << "\nexpected\n"
                                                      << expected;
  // The joint below the merged link keeps its place: wr's pivot in a is b's origin plus
  // Rz(pi/2) (-0.5, 0, -0.1) = (0, 0.2, 0.1) + (0, -0.5, -0.1) = (0, -0.3, 0).
  ASSERT_EQ(body.getNumLinks(), 2);
  const auto right = std::find_if(built.drive_wheels().begin(), built.drive_wheels().end(),
                                  [](const DriveWheelLink& wheel) { return !wheel.left; });
  ASSERT_NE(right, built.drive_wheels().end());
  const btVector3 pivot = built.joint_pivot_in_base(right->link);
  EXPECT_NEAR(pivot.x(), 0.0, 1e-12);
  EXPECT_NEAR(pivot.y(), -0.3, 1e-12);
  EXPECT_NEAR(pivot.z(), 0.0, 1e-12);
  const btVector3 axis = built.joint_axis_in_base(right->link);
  EXPECT_NEAR(axis.y(), 1.0, 1e-12);  // x in b is y in a
}

TEST(PhysicsUrdfBuilderTest, PayloadAddsMassToTheBase) {
  const RobotModel robot = model_from_string(kMergedUrdf);
  GroundWorld world(PhysicsConfig{});
  const UrdfMultibody built(robot, PayloadConfig{6.0, {1.0, 0.0, 0.0}, {0.1, 0.1, 0.1}},
                            btTransform::getIdentity(), MultibodyBuildOptions{}, world.world());
  EXPECT_NEAR(built.body().getBaseMass(), 9.0, 1e-12);
  EXPECT_NEAR(built.total_mass(), 10.0, 1e-12);
}

TEST(PhysicsUrdfBuilderTest, RejectsAMissingDriveJointNamingIt) {
  RobotModel robot = model_from_string(kMergedUrdf);
  robot.drive_joints.right = {"nope"};
  GroundWorld world(PhysicsConfig{});
  try {
    UrdfMultibody built(robot, std::nullopt, btTransform::getIdentity(), MultibodyBuildOptions{},
                        world.world());
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "inline.urdf: drive joint nope not found");
  }
}

}  // namespace
}  // namespace wmr
