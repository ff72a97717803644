#include "sim/bullet/physics_plant.h"

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/bullet/disturbance_wrenches.h"
#include "sim/bullet/heading_frame.h"
#include "sim/bullet/joint_dynamics.h"
#include "sim/bullet/plant_state_readout.h"
#include "sim/bullet/robot_placement.h"
#include "sim/bullet/support_loads.h"
#include "sim/bullet/wheel_actuation.h"
#include "sim/io/input_error.h"
#include "sim/io/warning.h"

namespace wmr {

// The plant is its components, each with one job (their headers): the drive train's
// torques (WheelActuation), the URDF's joint damping and friction (JointDynamics), the
// disturbances' wrenches (DisturbanceWrenches), the frame
// that turns with the robot (HeadingFrame), the initial placement (RobotPlacement) and
// the state read off after each step (PlantStateReadout). This file orders them.
namespace {

/// A force [N] or height [mm] as a reader wants it: four significant digits.
std::string figure(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

/// Drive wheels carrying under half of what a rigid chassis would put on them
/// (SupportLoads::drive_wheels_rigid) after settling: the casters hold the robot up, and
/// the wheels have little or no traction. Empty when they carry their share.
std::string describe_caster_load(const RobotModel& robot, const SupportLoads& loads) {
  if (loads.others.empty() || !(loads.drive_wheels < 0.5 * loads.drive_wheels_rigid)) return {};
  std::string text = "the casters carry the robot: after settling the drive wheels carry " +
                     figure(loads.drive_wheels) + " N";
  for (const SupportLoad& other : loads.others) {
    text += ", '" + other.link + "' " + figure(other.force) + " N";
  }
  text +=
      " (a rigid chassis would put " + figure(loads.drive_wheels_rigid) + " N on the drive wheels)";
  std::string heights;
  for (const auto& [caster, height] : robot.fixed_caster_height) {
    heights += std::string(heights.empty() ? "" : ", ") + "'" + caster + "' " +
               figure(std::abs(height) * 1e3) + " mm " + (height < 0.0 ? "below" : "above");
  }
  if (!heights.empty())
    text += "; the casters' lowest points lie " + heights + " the drive wheels' ground";
  return text;
}

}  // namespace

struct PhysicsPlant::Impl {
  Impl(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options);

  // Declared before `robot`: the world outlives the bodies in it.
  GroundWorld world;
  double wheel_radius;                // nominal [m]
  std::array<double, 2> true_radius;  // left, right as simulated (uncertainty) [m]
  btVector3 axle_centre;              // in the root link frame [m]
  DisturbanceWrenches disturbances;
  PlantStateReadout readout;
  std::unique_ptr<UrdfMultibody> robot;
  std::unique_ptr<WheelActuation> actuation;
  std::unique_ptr<JointDynamics> joint_dynamics;  // after `robot`: removed from the world first
  HeadingFrame frame;
  std::string caster_load_problem;  // empty unless the casters carry the robot
  long step_count{0};
  PlantState state;
};

PhysicsPlant::Impl::Impl(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options)
    : world(config.physics),
      wheel_radius(config.robot.wheel_radius),
      true_radius{config.robot.wheel_radius * config.uncertainty.wheel_radius_scale[0],
                  config.robot.wheel_radius * config.uncertainty.wheel_radius_scale[1]},
      axle_centre(config.robot.axle_centre.x(), config.robot.axle_centre.y(),
                  config.robot.axle_centre.z()),
      disturbances(config.disturbances, config.physics.dt, config.seed),
      readout(axle_centre, true_radius, config.initial_pose.theta) {
  if (!(wheel_radius > 0.0)) {
    throw InputError(config.robot.source.string() + ": wheel radius must be > 0 (got " +
                     std::to_string(wheel_radius) + ")");
  }
  check_motor_config(config.motors);  // first: the build below uses its rotor inertia
  MultibodyBuildOptions build = options;
  for (const auto& [link, mu] : config.physics.link_friction) build.link_friction[link] = mu;
  build.uncertainty = config.uncertainty;
  build.drive_wheel_armature =
      config.motors.gear_ratio * config.motors.gear_ratio * config.motors.rotor_inertia;
  robot = std::make_unique<UrdfMultibody>(config.robot, config.payload, btTransform::getIdentity(),
                                          build, world.world());
  actuation = std::make_unique<WheelActuation>(config.motors, config.physics.dt, *robot);
  std::vector<int> drive_links;
  for (const DriveWheelLink& wheel : robot->drive_wheels()) drive_links.push_back(wheel.link);
  joint_dynamics =
      std::make_unique<JointDynamics>(*robot, drive_links, config.physics.dt, world.world());
  disturbances.attach(config.robot, *robot);

  RobotPlacement placement(*robot, world, axle_centre, wheel_radius);
  placement.settle(config.initial_pose, actuation->wheels());
  caster_load_problem =
      describe_caster_load(config.robot, read_support_loads(*robot, world, actuation->wheels()));
  if (!caster_load_problem.empty()) warn(config.robot.source.string() + ": " + caster_load_problem);
  placement.set_velocity(config.initial_velocity, actuation->wheels(), true_radius);
  robot->update_transforms();
  frame.realign(*robot, world);
  state.pose.theta = config.initial_pose.theta;
  readout.read(*robot, world, frame.world_from_sim(), *actuation, state);
  state.pose.theta = config.initial_pose.theta;
}

PhysicsPlant::PhysicsPlant(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options) {
  try {
    impl_ = std::make_unique<Impl>(config, options);
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

PhysicsPlant::~PhysicsPlant() = default;

void PhysicsPlant::set_wheel_speed_setpoints(const WheelSpeeds& setpoints) {
  impl_->actuation->set_wheel_speed_setpoints(setpoints);
}

void PhysicsPlant::set_motor_voltages(double left, double right) {
  impl_->actuation->set_motor_voltages(left, right);
}

void PhysicsPlant::set_joint_torques(double left, double right) {
  impl_->actuation->set_joint_torques(left, right);
}

void PhysicsPlant::step() {
  Impl& p = *impl_;
  p.readout.begin_step(*p.robot, p.frame.world_from_sim());
  p.actuation->apply(p.robot->body(), p.step_count);
  p.joint_dynamics->apply(p.robot->body());
  p.disturbances.apply(p.step_count, p.frame.world_from_sim(), *p.robot, &p.state.disturbance_force,
                       &p.state.disturbance_torque);
  p.world.step();
  p.robot->sync_extra_colliders();
  p.frame.realign(*p.robot, p.world);
  ++p.step_count;
  p.readout.read(*p.robot, p.world, p.frame.world_from_sim(), *p.actuation, p.state);
}

const PlantState& PhysicsPlant::state() const { return impl_->state; }

std::string PhysicsPlant::failure_hint() const { return impl_->caster_load_problem; }

double PhysicsPlant::time() const {
  return static_cast<double>(impl_->step_count) * impl_->world.physics().dt;
}

double PhysicsPlant::dt() const { return impl_->world.physics().dt; }

const UrdfMultibody& PhysicsPlant::robot() const { return *impl_->robot; }

}  // namespace wmr
