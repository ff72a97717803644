#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/command_limits.h"
#include "controller/parameter_values.h"
#include "controller/path_parameters.h"
#include "controller/pose.h"
#include "controller/rate_limiter.h"
#include "controller/reference_trajectory.h"
#include "controller/tracking_controller.h"
#include "sim/drive/motor_config.h"
#include "sim/outputs/log_writer.h"
#include "sim/robot/payload_config.h"
#include "sim/robot/robot_model.h"
#include "sim/robot/uncertainty_config.h"
#include "sim/run/disturbance_config.h"
#include "sim/run/encoder_model.h"
#include "sim/run/expectations.h"
#include "sim/run/metrics_config.h"
#include "sim/run/run_config.h"
#include "sim/scenario/external_law_factory.h"
#include "sim/scenario/scenario_override.h"
#include "sim/world/physics_config.h"

namespace wmr {

/// A scenario, as loaded and validated from YAML. Plain data: each section is the
/// parameter struct of the component it configures (with its units and defaults);
/// the keys, bounds and docs are declared once in sim/scenario/scenario_schema*.cc and
/// listed in scenarios/REFERENCE.md.

enum class PlantMode { kKinematic, kPhysics };
enum class CameraMode { kFollow, kTop, kFixed };

/// A registered reference path (sim/scenario/trajectory_registry.h) and its shape.
struct TrajectoryConfig {
  std::string type{"circle"};  // a name in trajectory_registry()
  Pose2 start;                 // reference pose at t = 0 (figure eight: its crossing point)
  PathParameters parameters;   // the entry's declared keys, validated, defaults filled in
};

/// `controller.type` of a law from a plugin library (controller/plugin/wmrsim/
/// controller_plugin.h) rather than the registry.
inline constexpr const char* kPluginControllerType = "plugin";
/// `controller.type` of a law written as a Python class (sim/scenario/python_law_bridge.h).
inline constexpr const char* kPythonControllerType = "python";

/// A law the scenario brings: a plugin library's (`controller: {type: plugin, library:
/// ..., parameters: ...}`) or a Python class's (`{type: python, module: ..., class: ...,
/// parameters: ...}`).
struct PluginControllerConfig {
  std::filesystem::path file;  // the library or the .py module, resolved against the
                               // scenario's folder
  std::string class_name;      // type python: the class in the module; empty for a plugin
  ParameterValues parameters;  // controller.parameters, finite numbers in the order written
  std::shared_ptr<const ExternalLawFactory> loaded;  // opened at load, never null
  std::string law_name;  // name() of the instance built at load to validate the parameters
};

/// A tracking law, registered (sim/scenario/controller_registry.h) or from a plugin, and
/// how it is run.
struct ControllerConfig {
  std::string type{"improved_smc"};  // a name in controller_registry(), "plugin" or "python"
  double period{0.1};     // control period h [s], a positive multiple of physics.dt (paper: 0.1)
  ParameterValues gains;  // the entry's declared gains, defaults filled in; empty for a plugin
  std::optional<PluginControllerConfig> plugin;  // set exactly when type is "plugin" or "python"
  CommandLimits limits;                          // paper section 3: 1.5 m/s, 1.5 rad/s
  CommandRateLimits rate_limits;                 // acceleration and jerk; none by default
  std::optional<double> wheel_speed_limit;  // [rad/s]; unset: none (the paper limits only v, w)
};

struct RenderConfig {
  int width{640};    // [px], > 0
  int height{480};   // [px], > 0
  double fps{30.0};  // frames per simulated second, > 0
  CameraMode camera{CameraMode::kFollow};
  std::array<double, 3> camera_position{0.0, -4.0, 3.0};  // fixed camera eye [m]
  std::array<double, 3> camera_target{0.0, 0.0, 0.0};     // fixed camera target [m]
};

struct Scenario {
  std::filesystem::path source;             // the YAML file
  std::vector<ScenarioOverride> overrides;  // applied to it at load (--set, say), in order
  std::string name;
  std::filesystem::path robot_file;               // resolved against the scenario's folder
  std::map<std::string, std::string> robot_args;  // a xacro robot's args, each value's text
                                                  // as written (RobotLoadOptions::xacro_args)
  DriveJointNames drive_joints;
  std::vector<std::filesystem::path> package_paths;  // searched for package:// meshes first
  RobotModel robot;
  std::optional<double> track_width;  // b of the controller, odometry and kinematic model
                                      // [m]; unset: robot.track_width
  PlantMode mode{PlantMode::kPhysics};
  double duration{0.0};   // simulated time [s], > 0
  std::uint64_t seed{0};  // seeds every random source of the run
  PhysicsConfig physics;
  std::optional<MotorConfig> motors;  // unset: sized from the robot at plant construction
  std::optional<PayloadConfig> payload;
  UncertaintyConfig uncertainty;
  std::vector<DisturbanceConfig> disturbances;  // physics mode
  TrajectoryConfig trajectory;
  Pose2 initial_pose;             // robot pose at t = 0 [m, m, rad]
  BodyVelocity initial_velocity;  // robot body velocity at t = 0 [m/s, rad/s]
  ControllerConfig controller;
  FeedbackSource feedback{FeedbackSource::kOdometry};
  EncoderConfig encoders;
  CommunicationConfig communication;
  LogConfig log;
  RenderConfig render;
  MetricsConfig metrics;
  std::vector<MetricExpectation> expect;
};

/// The track width b that the controller, the odometry and the kinematic model use [m]:
/// the scenario's track_width, else the URDF's (RobotModel::track_width).
double model_track_width(const Scenario& scenario);

/// The run loop's part of a scenario.
RunConfig run_config(const Scenario& scenario);

/// The scenario's reference and law, built from their registries.
/// REQUIRES: a validated scenario (its types are registered, its parameters declared).
std::unique_ptr<ReferenceTrajectory> make_reference_trajectory(const TrajectoryConfig& config);
/// A plugin's or Python law throws what its constructor throws (validated at load, so only what
/// varies between constructions).
std::unique_ptr<TrackingController> make_controller(const ControllerConfig& config);

/// The name outputs (summary.json, reports, comparisons) give the law: the registered
/// type, or the plugin's or Python law's own name().
std::string controller_name(const ControllerConfig& config);

/// Names used in outputs.
const char* to_string(PlantMode mode);
const char* to_string(FeedbackSource feedback);

}  // namespace wmr
