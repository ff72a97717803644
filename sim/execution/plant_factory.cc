#include "sim/execution/plant_factory.h"

#include <algorithm>
#include <stdexcept>

#include "sim/drive/motor_sizing.h"
#include "sim/io/input_error.h"
#include "sim/plant/kinematic_plant.h"

namespace wmr {
namespace {

/// The least of a limit over the drive joints that state one.
std::optional<double> least_limit(const RobotModel& robot,
                                  const std::map<std::string, double>& limits) {
  std::optional<double> least;
  for (const std::string& joint : robot.all_drive_joints()) {
    const auto found = limits.find(joint);
    if (found != limits.end()) least = least ? std::min(*least, found->second) : found->second;
  }
  return least;
}

}  // namespace

MotorSizingInput motor_sizing_input(const Scenario& scenario) {
  const RobotModel& robot = scenario.robot;
  MotorSizingInput input;
  input.mass = robot.total_mass + (scenario.payload ? scenario.payload->mass : 0.0);
  input.wheel_radius = robot.wheel_radius;
  input.wheel_inertia = robot.wheel_inertia;
  input.drive_wheels = static_cast<int>(robot.all_drive_joints().size());
  // The fastest wheel the command limits ask for: full speed while turning at full rate.
  const CommandLimits& limits = scenario.controller.limits;
  input.max_wheel_speed =
      (limits.v_max + 0.5 * limits.w_max * robot.track_width) / robot.wheel_radius;
  if (scenario.controller.wheel_speed_limit) {
    input.max_wheel_speed = std::min(input.max_wheel_speed, *scenario.controller.wheel_speed_limit);
  }
  // A frictionless ground sets no traction limit: size for the default ground instead.
  input.friction = scenario.physics.ground_friction > 0.0 ? scenario.physics.ground_friction : 0.8;
  input.effort_limit = least_limit(robot, robot.joint_effort_limit);
  input.velocity_limit = least_limit(robot, robot.joint_velocity_limit);
  input.dt = scenario.physics.dt;
  return input;
}

MotorConfig motors_for(const Scenario& scenario) {
  if (scenario.motors) return *scenario.motors;
  try {
    return size_motors(motor_sizing_input(scenario));
  } catch (const std::invalid_argument& error) {
    throw InputError(scenario.robot.source.string() + ": cannot size motors for this robot: " +
                     error.what() + " (give a motors: block)");
  }
}

PhysicsPlantConfig physics_plant_config(const Scenario& scenario) {
  return {scenario.robot,       scenario.physics,      motors_for(scenario),
          scenario.payload,     scenario.initial_pose, scenario.initial_velocity,
          scenario.uncertainty, scenario.disturbances, scenario.seed};
}

std::unique_ptr<Plant> make_plant(const Scenario& scenario) {
  if (scenario.mode == PlantMode::kKinematic) {
    return std::make_unique<KinematicPlant>(
        DifferentialDrive(scenario.robot.wheel_radius, model_track_width(scenario)),
        scenario.initial_pose, scenario.initial_velocity, scenario.physics.dt);
  }
  return std::make_unique<PhysicsPlant>(physics_plant_config(scenario));
}

}  // namespace wmr
