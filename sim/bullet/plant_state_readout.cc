#include "sim/bullet/plant_state_readout.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>

#include "controller/angle.h"
#include "sim/bullet/robot_ground_contacts.h"

namespace wmr {
namespace {

// Below this speed [m/s] the slip ratio's denominator stops shrinking, so a robot at
// rest reports ~0 rather than the ratio of two round-off residues.
constexpr double kSlipSpeedFloor = 1e-3;

/// Pose, height and attitude of the axle centre; *yaw gets the base link's heading.
void read_pose(const btTransform& base_link, const btVector3& axle_centre, double previous_yaw,
               double* yaw, PlantState& state) {
  const btMatrix3x3& rotation = base_link.getBasis();
  const btVector3 x_axis = rotation.getColumn(0);
  const btVector3 y_axis = rotation.getColumn(1);
  const btVector3 z_axis = rotation.getColumn(2);
  *yaw = std::atan2(x_axis.y(), x_axis.x());
  const btVector3 axle = base_link * axle_centre;
  state.pose.x = axle.x();
  state.pose.y = axle.y();
  state.pose.theta += wrap_angle(*yaw - previous_yaw);
  state.tilt = std::acos(std::clamp(z_axis.z(), -1.0, 1.0));
  state.z = axle.z();
  state.pitch = std::asin(std::clamp(-x_axis.z(), -1.0, 1.0));
  state.roll = std::atan2(y_axis.z(), z_axis.z());
}

/// Contact forces: impulse (normal and both friction directions) over dt, as the force on
/// the robot's collider; the normal force is its vertical (ground-normal) part.
void read_contacts(const UrdfMultibody& robot, const GroundWorld& world,
                   const WheelActuation& actuation, PlantState& state) {
  double normal[3] = {0.0, 0.0, 0.0};  // left wheels, right wheels, everything else
  bool touching[3] = {false, false, false};
  const double dt = world.physics().dt;
  for_each_robot_ground_contact(robot, world, [&](const RobotGroundContact& c) {
    int group = 2;
    for (const DrivenWheel& wheel : actuation.wheels()) {
      if (wheel.link.link == c.link) group = wheel.link.left ? 0 : 1;
    }
    const btManifoldPoint& point = c.point;
    const btVector3 impulse = point.m_normalWorldOnB * point.m_appliedImpulse +
                              point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                              point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2;
    normal[group] += c.sign * impulse.z() / dt;
    if (point.m_appliedImpulse > 0.0 || point.getDistance() <= 0.0) touching[group] = true;
  });
  state.normal_force_l = normal[0];
  state.normal_force_r = normal[1];
  state.normal_force_caster = normal[2];
  state.contact_l = touching[0];
  state.contact_r = touching[1];
}

}  // namespace

PlantStateReadout::PlantStateReadout(const btVector3& axle_centre,
                                     const std::array<double, 2>& true_radius,
                                     double initial_heading)
    : axle_centre_(axle_centre),
      true_radius_(true_radius),
      previous_yaw_(wrap_angle(initial_heading)) {}

void PlantStateReadout::begin_step(const UrdfMultibody& robot, const btTransform& world_from_sim) {
  step_start_base_link_ = world_from_sim * robot.base_link_world_transform();
  step_start_com_ = world_from_sim * robot.body().getBasePos();
}

void PlantStateReadout::read(const UrdfMultibody& robot, const GroundWorld& world,
                             const btTransform& world_from_sim, const WheelActuation& actuation,
                             PlantState& state) {
  const btMultiBody& body = robot.body();
  const btTransform base_link = world_from_sim * robot.base_link_world_transform();
  double yaw = 0.0;
  read_pose(base_link, axle_centre_, previous_yaw_, &yaw, state);
  previous_yaw_ = yaw;

  // Velocities are those at the end of the step, taken in the configuration at its start:
  // the step's contact rows (no slip while sticking) were built there, and the positions
  // then moved with the new velocities (semi-implicit Euler). Measured in the end pose
  // instead, a robot rolling without slip showed a lateral velocity of |v w| dt, a turn of
  // the frame, not a slip (paper circle: 2.3 mm/s at 1 ms, 11 mm/s at 5 ms).
  const btMatrix3x3& to_world = world_from_sim.getBasis();
  const btVector3 omega = to_world * body.getBaseOmega();
  const btVector3 com_velocity = to_world * body.getBaseVel();
  const btTransform& solved = step_start_base_link_.value_or(base_link);
  const btVector3 com =
      step_start_base_link_ ? step_start_com_ : world_from_sim * body.getBasePos();
  const btVector3 solved_x = solved.getBasis().getColumn(0);
  const auto velocity_of = [&](const btVector3& point_in_base) {
    return com_velocity + omega.cross(solved * point_in_base - com);
  };
  const btVector3 axle_velocity = velocity_of(axle_centre_);
  state.v = axle_velocity.dot(solved_x);
  state.v_lat = axle_velocity.dot(solved.getBasis().getColumn(1));
  state.w = omega.dot(solved.getBasis().getColumn(2));

  // Per side: mean angle, speed, slip, current and voltage; summed torque and normal force.
  struct Side {
    double angle{0}, speed{0}, slip{0}, torque{0}, current{0}, voltage{0};
    int count{0};
  } left, right;
  const bool motors_on = actuation.motors_on();
  for (const DrivenWheel& wheel : actuation.wheels()) {
    Side& side = wheel.link.left ? left : right;
    const double speed = forward_speed(body, wheel);
    const double rolling = true_radius_[wheel.link.left ? 0 : 1] * speed;
    const double ground = velocity_of(robot.joint_pivot_in_base(wheel.link.link)).dot(solved_x);
    side.angle += wheel.link.sign * body.getJointPos(wheel.link.link);
    side.speed += speed;
    side.slip +=
        (rolling - ground) / std::max({std::abs(rolling), std::abs(ground), kSlipSpeedFloor});
    side.torque += wheel.applied_torque;
    side.current += motors_on ? wheel.motor.current() : 0.0;
    side.voltage += motors_on ? wheel.motor.voltage() : 0.0;
    ++side.count;
  }
  const auto mean = [](double sum, const Side& side) { return sum / side.count; };
  state.wheel_angle_l = mean(left.angle, left);
  state.wheel_angle_r = mean(right.angle, right);
  state.wheel_w_l = mean(left.speed, left);
  state.wheel_w_r = mean(right.speed, right);
  state.slip_l = mean(left.slip, left);
  state.slip_r = mean(right.slip, right);
  state.torque_l = left.torque;
  state.torque_r = right.torque;
  state.motor_current_l = mean(left.current, left);
  state.motor_current_r = mean(right.current, right);
  state.motor_voltage_l = mean(left.voltage, left);
  state.motor_voltage_r = mean(right.voltage, right);

  read_contacts(robot, world, actuation, state);
}

}  // namespace wmr
