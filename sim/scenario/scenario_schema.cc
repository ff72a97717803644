// The root of a scenario file: its keys in reading order, each section's reader (most
// in the scenario_schema_*.cc file of its concept), and the trajectory section.

#include "sim/scenario/scenario_schema.h"

#include <cstdint>
#include <optional>
#include <system_error>

#include "sim/scenario/scenario_schema_keys.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr {

using scenario_schema_detail::joined;
using scenario_schema_detail::read_communication;
using scenario_schema_detail::read_controller;
using scenario_schema_detail::read_disturbances;
using scenario_schema_detail::read_expect;
using scenario_schema_detail::read_obstacles;
using scenario_schema_detail::read_terrain;
using scenario_schema_detail::section_key;
using scenario_schema_detail::string_key;

namespace {

void read_trajectory(const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, TrajectoryConfig& trajectory) {
  YamlMap map(node, path, file);
  const TrajectoryRegistry& registry = trajectory_registry();
  const std::vector<std::string> types = registry.names();
  const TrajectoryEntry& entry =
      registry.entries()[as_choice(file, map.required("type"), map.path_of("type"), types)];
  trajectory.type = entry.name;
  if (auto start = entry.uses_start ? map.optional("start") : std::optional<YAML::Node>()) {
    const std::vector<double> v = as_number_list(file, *start, map.path_of("start"), 3);
    trajectory.start = {v[0], v[1], v[2]};
  }
  read_parameters(map, entry.parameters, trajectory.parameters);
  map.finish();
  if (entry.check) entry.check(trajectory.parameters);
}

/// `robot_args`: NAME: scalar, each value kept as its text as written.
void read_robot_args(const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& s) {
  YamlMap args(node, path, file);
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    const std::string key_path = args.path_of(name);
    if (name.empty()) throw_at(file, entry.first, path, "expected an arg name");
    const YAML::Node value = *args.optional(name);
    if (!value.IsScalar()) {
      throw_at(file, value, key_path, "expected a number, string or boolean");
    }
    s.robot_args[name] = value.Scalar();
  }
  args.finish();
}

}  // namespace

const StructSchema<Scenario>& scenario_root_schema() {
  static const auto schema =
      StructSchema<Scenario>("", "the top level of a scenario file")
          .custom(
              string_key("name", "plain name; names the default output folder out/NAME"),
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 Scenario& s) { s.name = as_plain_name(file, node, path); },
              true)
          .choice("mode", &Scenario::mode, {"kinematic", "physics"},
                  "the paper's Euler model (eq. 7) or the URDF in Bullet with motors")
          .number("duration", &Scenario::duration, Bound::kPositive, "s", "simulated time", true)
          .custom({"seed", "integer", "", "0", ">= 0", "seeds every random source of the run"},
                  [](const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& s) {
                    const long long value = as_integer(file, node, path);
                    if (value < 0) throw_at(file, node, path, "must be >= 0");
                    s.seed = static_cast<std::uint64_t>(value);
                  })
          .section(section_key("physics", "physics", "the physics step and the ground"),
                   &Scenario::physics, &physics_schema, true)
          .custom(section_key("motors", "motors", "drive motors and drivers", "map",
                              "sized from the robot (sim/drive/motor_sizing.h)"),
                  [](const YAML::Node& node, const std::string&, const std::filesystem::path& file,
                     Scenario& s) {
                    MotorConfig motors;  // a given block starts from the paper robot's motors
                    motors_schema().read(node, file, motors);
                    s.motors = motors;
                  })
          .custom(section_key("payload", "payload", "extra mass on the chassis", "map", "none"),
                  [](const YAML::Node& node, const std::string&, const std::filesystem::path& file,
                     Scenario& s) {
                    PayloadConfig payload;
                    payload_schema().read(node, file, payload);
                    s.payload = payload;
                  })
          .custom(
              section_key("trajectory", "trajectory", "the reference path"),
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 Scenario& s) { read_trajectory(node, path, file, s.trajectory); },
              true)
          .pose("initial_pose", &Scenario::initial_pose, "the robot's axle centre at t = 0", true)
          .custom({"initial_velocity", "[v, w]", "m/s, rad/s", "[0, 0]", "",
                   "the robot's body velocity at t = 0", "", 2},
                  [](const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& s) {
                    const std::vector<double> v = as_number_list(file, node, path, 2);
                    s.initial_velocity = {v[0], v[1]};
                  })
          .custom(section_key("controller", "controller", "the tracking law and its period"),
                  read_controller, true)
          .choice("feedback", &Scenario::feedback, {"ground_truth", "odometry"},
                  "the pose the controller sees",
                  "ground_truth in kinematic mode, odometry in physics mode")
          .section(section_key("encoders", "encoders", "wheel encoders"), &Scenario::encoders,
                   &encoders_schema)
          .section(section_key("uncertainty", "uncertainty",
                               "the simulated robot's deviation from its URDF"),
                   &Scenario::uncertainty, &uncertainty_schema)
          .custom(
              section_key("terrain", "terrain", "the ground's shape", "map", "flat"),
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 Scenario& s) { read_terrain(node, path, file, s.physics.terrain); })
          .custom(section_key("obstacles", "obstacles[]", "static boxes on the ground",
                              "list of maps", "none"),
                  read_obstacles)
          .custom(section_key("disturbances", "disturbances[]",
                              "forces and torques on the robot over time", "list of maps", "none"),
                  read_disturbances)
          .custom(section_key("communication", "communication",
                              "delay and loss of commands on their way to the drivers"),
                  read_communication)
          .section(section_key("log", "log", "log.csv"), &Scenario::log, &log_schema)
          .section(section_key("render", "render", "frames and video"), &Scenario::render,
                   &render_schema)
          .section(section_key("metrics", "metrics", "metric settings"), &Scenario::metrics,
                   &metrics_schema)
          .custom(
              section_key("expect", "expect", "thresholds that wmrsim check applies", "map",
                          "none"),
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 Scenario& s) { s.expect = read_expect(node, path, file); })
          .section(section_key("drive_joints", "drive_joints", "the driven wheels' joint names",
                               "map", "left_wheel_joint, right_wheel_joint"),
                   &Scenario::drive_joints, &drive_joints_schema)
          .custom({"track_width", "number", "m", "the URDF's drive-joint track", "> 0",
                   "b of the controller, odometry and kinematic model (skid steer: the "
                   "effective track, its geometric one times ~1.5-2)"},
                  [](const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& s) {
                    const double b = as_finite_number(file, node, path);
                    if (!(b > 0.0)) throw_at(file, node, path, "must be > 0");
                    s.track_width = b;
                  })
          .custom({"package_paths", "list of strings", "", "none", "",
                   "folders searched for package:// meshes before $ROS_PACKAGE_PATH, relative "
                   "to the scenario file"},
                  [](const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& s) {
                    if (!node.IsSequence())
                      throw_at(file, node, path, "expected a list of folders");
                    for (std::size_t i = 0; i < node.size(); ++i) {
                      const std::string item = path + "[" + std::to_string(i) + "]";
                      const std::filesystem::path folder =
                          file.parent_path() / as_string(file, node[i], item);
                      std::error_code ec;
                      if (!std::filesystem::is_directory(folder, ec)) {
                        throw_at(file, node[i], item, "not a folder: " + folder.string());
                      }
                      s.package_paths.push_back(folder);
                    }
                  })
          .custom(
              string_key("robot", "the robot's URDF or xacro file, relative to the scenario file"),
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 Scenario& s) {
                s.robot_file = file.parent_path() / as_string(file, node, path);
                std::error_code ec;
                if (!std::filesystem::exists(s.robot_file, ec)) {
                  throw_at(file, node, path, "no such file: " + s.robot_file.string());
                }
                if (!std::filesystem::is_regular_file(s.robot_file, ec)) {
                  throw_at(file, node, path, "not a regular file: " + s.robot_file.string());
                }
              },
              true)
          .custom(section_key("robot_args", "robot_args", "a xacro robot's args", "map", "none"),
                  read_robot_args);
  return schema;
}

SectionDoc robot_args_section_doc() {
  SectionDoc doc{"robot_args",
                 "",
                 "values of the `<xacro:arg>`s of a xacro robot file, as `xacro FILE NAME:=VALUE` "
                 "passes them: each value's text as written; an arg not given takes its default",
                 {KeyDoc{"NAME", "number, string or boolean", "", "the arg's default",
                         "an arg the file declares or reads",
                         "`$(arg NAME)` in the robot file; sweepable as robot_args.NAME"}}};
  doc.any_key = true;
  return doc;
}

SectionDoc trajectory_section_doc() {
  std::vector<std::string> in_world;  // paths that take no start
  for (const TrajectoryEntry& t : trajectory_registry().entries()) {
    if (!t.uses_start) in_world.push_back(t.name);
  }
  return {"trajectory",
          "",
          "the reference path: `type` picks a registered path, whose own keys follow",
          {KeyDoc{"type", "choice", "", "required",
                  "one of " + joined(trajectory_registry().names()), "the registered path"},
           KeyDoc{"start", "[x, y, theta]", "m, m, rad", "[0, 0, 0]", "",
                  "the reference pose at t = 0" +
                      (in_world.empty() ? std::string()
                                        : " (not a key of " + joined(in_world) +
                                              ", whose keys are in world coordinates)"),
                  "", 3}}};
}

}  // namespace wmr
