// Tests the URDF's joint <dynamics damping friction> in Bullet against closed form: a free
// caster wheel spins down exponentially under viscous damping and linearly under Coulomb
// friction, then sticks; both stay stable for a wheel of tiny inertia; a drive wheel's
// damping adds to its motor's losses.
#include "sim/bullet/joint_dynamics.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sim/bullet/ground_world.h"
#include "sim/bullet/wheel_actuation.h"
#include "sim/drive/dc_motor.h"
#include "sim/robot/robot_model.h"

namespace wmr {
namespace {

constexpr double kDt = 0.001;  // [s], the shipped scenarios' physics step

/// A heavy body (1000 kg, 1e5 kg m^2 about each axis) with two drive wheels of axial
/// inertia `drive_inertia` and a caster wheel of `caster_inertia`, all about y through their
/// centres of mass. Against the body the wheels' spin has the inertia J_w J_b / (J_b + k J_w)
/// (k wheels spinning), within 2e-5 of J_w for J_w <= 1 kg m^2: the body barely turns.
std::string robot_xml(double caster_inertia, const std::string& caster_dynamics,
                      double drive_inertia = 1e-3, const std::string& drive_dynamics = "") {
  const auto wheel = [](const std::string& name, const std::string& xyz, double inertia,
                        const std::string& dynamics) {
    const auto text = [](double value) {
      std::ostringstream out;
      out << std::setprecision(17) << value;
      return out.str();
    };
    const std::string across = text(0.6 * inertia);  // keeps I_a + I_b >= I_c
    return "<joint name='" + name + "_joint' type='continuous'><parent link='base'/><child link='" +
           name + "'/><origin xyz='" + xyz + "'/><axis xyz='0 1 0'/>" + dynamics +
           "</joint><link name='" + name +
           "'><collision><geometry><sphere radius='0.05'/></geometry></collision><inertial><mass "
           "value='0.1'/><inertia ixx='" +
           across + "' iyy='" + text(inertia) + "' izz='" + across +
           "' ixy='0' ixz='0' iyz='0'/></inertial></link>";
  };
  return "<robot name='spinner'><link name='base'><inertial><mass value='1000'/><inertia "
         "ixx='1e5' iyy='1e5' izz='1e5' ixy='0' ixz='0' iyz='0'/></inertial></link>" +
         wheel("left_wheel", "0 0.2 0", drive_inertia, drive_dynamics) +
         wheel("right_wheel", "0 -0.2 0", drive_inertia, drive_dynamics) +
         wheel("caster", "-0.3 0 -0.02", caster_inertia, caster_dynamics) + "</robot>";
}

/// The robot 1 m above the ground in a world without gravity: no contact, only the joints.
class FreeWheels : public ::testing::Test {
 protected:
  void build(const std::string& xml) {
    // The previous robot leaves the previous world first.
    dynamics_.reset();
    robot_.reset();
    world_.reset();
    drive_links_.clear();
    model_ = parse_robot_model(xml, "spinner.urdf", RobotLoadOptions{});
    PhysicsConfig physics;
    physics.dt = kDt;
    world_ = std::make_unique<GroundWorld>(physics);
    world_->world().setGravity(btVector3(0, 0, 0));
    btTransform lifted = btTransform::getIdentity();
    lifted.setOrigin(btVector3(0, 0, 1));
    robot_ = std::make_unique<UrdfMultibody>(model_, std::nullopt, lifted, MultibodyBuildOptions{},
                                             world_->world());
    for (const DriveWheelLink& wheel : robot_->drive_wheels()) drive_links_.push_back(wheel.link);
    dynamics_ = std::make_unique<JointDynamics>(*robot_, drive_links_, kDt, world_->world());
    caster_ = *robot_->link_of_joint("caster_joint");
  }
  void step(double caster_torque = 0.0) {
    dynamics_->apply(robot_->body());
    if (caster_torque != 0.0) robot_->body().addJointTorque(caster_, caster_torque);
    world_->step();
  }
  double caster_speed() const { return robot_->body().getJointVel(caster_); }
  void spin_caster(double speed) { robot_->body().setJointVel(caster_, speed); }

  RobotModel model_;
  std::unique_ptr<GroundWorld> world_;
  std::unique_ptr<UrdfMultibody> robot_;
  std::unique_ptr<JointDynamics> dynamics_;
  std::vector<int> drive_links_;
  int caster_{-1};
};

TEST_F(FreeWheels, ViscousDampingSpinsAFreeWheelDownAsExpOfMinusBTOverJ) {
  // J = 1e-3 kg m^2, b = 2e-3 N m s/rad: w(t) = w0 exp(-b t / J), time constant 0.5 s.
  // Implicit Euler gives w0 (1 + b dt / J)^(-t / dt), 0.1 % above it at t = 1 s (b dt / J =
  // 0.002 per step): 0.3 % tolerance.
  const double inertia = 1e-3, damping = 2e-3, w0 = 10.0;
  build(robot_xml(inertia, "<dynamics damping='0.002'/>"));
  spin_caster(w0);
  for (int i = 1; i <= 1000; ++i) {
    step();
    const double t = i * kDt;
    if (i % 250 == 0) {
      const double expected = w0 * std::exp(-damping * t / inertia);
      EXPECT_NEAR(caster_speed(), expected, 3e-3 * expected) << "t = " << t;
    }
  }
}

TEST_F(FreeWheels, CoulombFrictionDeceleratesAtFOverJThenSticks) {
  // J = 1e-3 kg m^2, f = 5e-3 N m: w(t) = w0 - (f / J) t, 5 rad/s^2, zero from t = 2 s on.
  const double inertia = 1e-3, friction = 5e-3, w0 = 10.0;
  build(robot_xml(inertia, "<dynamics friction='0.005'/>"));
  spin_caster(w0);
  for (int i = 1; i <= 3000; ++i) {
    step();
    const double t = i * kDt;
    if (i % 500 == 0 && t < 2.0) {
      EXPECT_NEAR(caster_speed(), w0 - friction / inertia * t, 1e-3 * w0) << "t = " << t;
    }
  }
  EXPECT_NEAR(caster_speed(), 0.0, 1e-9);
  // A load below f holds it still; one of 2 f turns it at (2 f - f) / J = 5 rad/s^2.
  for (int i = 0; i < 500; ++i) step(0.5 * friction);
  EXPECT_NEAR(caster_speed(), 0.0, 1e-9);
  for (int i = 0; i < 200; ++i) step(2.0 * friction);
  EXPECT_NEAR(caster_speed(), friction / inertia * 0.2, 1e-3);
}

TEST_F(FreeWheels, BothStayStableForACasterWheelOfTinyInertia) {
  // J = 1e-7 kg m^2 at dt = 1 ms: b = 1e-3 gives b dt / J = 10, where an explicit -b w
  // would multiply the speed by 1 - 10 = -9 each step. Implicit: w / (1 + 10) per step,
  // never past 0.
  build(robot_xml(1e-7, "<dynamics damping='0.001'/>"));
  spin_caster(5.0);
  double previous = 5.0;
  for (int i = 1; i <= 50; ++i) {
    step();
    const double w = caster_speed();
    EXPECT_GE(w, -1e-12) << "step " << i;  // round-off of the body's coupling only
    EXPECT_LE(w, previous) << "step " << i;
    if (i == 1) {
      EXPECT_NEAR(w, 5.0 / 11.0, 1e-3 * 5.0 / 11.0);
    }
    previous = w;
  }
  // f = 1e-3 N m takes f dt / J = 10 rad/s off per step at most: 5 rad/s stops in one step
  // and stays stopped, without chatter.
  build(robot_xml(1e-7, "<dynamics friction='0.001'/>"));
  spin_caster(5.0);
  for (int i = 1; i <= 50; ++i) {
    step();
    EXPECT_NEAR(caster_speed(), 0.0, 1e-9) << "step " << i;
  }
}

TEST_F(FreeWheels, ADriveWheelsDampingAddsToItsMotorsLosses) {
  // Motors at 0 V (L = 0, no Coulomb term): tau = -B w with B = N^2 k_t k_e / R + b_motor,
  // and the joint's b_joint on top, so w(t) = w0 exp(-(B + b_joint) t / J). J = 1 kg m^2
  // keeps (B + b_joint) dt / J at 0.003 (implicit Euler 0.15 % off at t = 0.5 s); w0 = 2 rad/s
  // keeps the current, k_e N w0 / R = 4 A, under the 10 A limit.
  MotorConfig motors;
  motors.coulomb_friction = 0.0;
  const double b_joint = 1.0, inertia = 1.0, w0 = 2.0;
  const double b_motor = DcMotor(motors).speed_damping();
  for (const double b : {0.0, b_joint}) {
    build(robot_xml(1e-3, "", inertia, b > 0.0 ? "<dynamics damping='1'/>" : ""));
    WheelActuation actuation(motors, kDt, *robot_);
    actuation.set_motor_voltages(0.0, 0.0);
    for (const DriveWheelLink& wheel : robot_->drive_wheels()) {
      robot_->body().setJointVel(wheel.link, wheel.sign * w0);
    }
    for (long i = 0; i < 500; ++i) {
      actuation.apply(robot_->body(), i);
      step();
    }
    const double expected = w0 * std::exp(-(b_motor + b) * 0.5 / inertia);
    for (const DrivenWheel& wheel : actuation.wheels()) {
      EXPECT_NEAR(forward_speed(robot_->body(), wheel), expected, 3e-3 * expected) << "b = " << b;
    }
  }
}

}  // namespace
}  // namespace wmr
