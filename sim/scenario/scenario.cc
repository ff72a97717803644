#include "sim/scenario/scenario.h"

#include "sim/scenario/controller_registry.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr {

RunConfig run_config(const Scenario& scenario) {
  RunConfig config;
  config.dt = scenario.physics.dt;
  config.duration = scenario.duration;
  config.control_period = scenario.controller.period;
  config.limits = scenario.controller.limits;
  config.rate_limits = scenario.controller.rate_limits;
  config.wheel_speed_limit = scenario.controller.wheel_speed_limit;
  config.wheel_radius = scenario.robot.wheel_radius;
  config.track_width = model_track_width(scenario);
  config.initial_pose = scenario.initial_pose;
  config.feedback = scenario.feedback;
  config.encoders = scenario.encoders;
  config.communication = scenario.communication;
  config.seed = scenario.seed;
  return config;
}

double model_track_width(const Scenario& scenario) {
  return scenario.track_width ? *scenario.track_width : scenario.robot.track_width;
}

std::unique_ptr<ReferenceTrajectory> make_reference_trajectory(const TrajectoryConfig& config) {
  return trajectory_registry().find(config.type)->make(config.start, config.parameters);
}

std::unique_ptr<TrackingController> make_controller(const ControllerConfig& config) {
  if (config.plugin) return config.plugin->loaded->make(config.plugin->parameters);
  return controller_registry().find(config.type)->make(config.gains, config.period);
}

std::string controller_name(const ControllerConfig& config) {
  return config.plugin ? config.plugin->law_name : config.type;
}

const char* to_string(PlantMode mode) {
  return mode == PlantMode::kKinematic ? "kinematic" : "physics";
}

const char* to_string(FeedbackSource feedback) {
  return feedback == FeedbackSource::kOdometry ? "odometry" : "ground_truth";
}

}  // namespace wmr
