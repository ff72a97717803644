#include "sim/scenario/scenario_loader.h"

#include <algorithm>
#include <cmath>

#include "controller/reference_limits_check.h"
#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/io/text_file.h"
#include "sim/io/warning.h"
#include "sim/outputs/log_writer.h"
#include "sim/scenario/controller_registry.h"
#include "sim/scenario/key_path.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/schema.h"
#include "sim/scenario/schema_reader.h"
#include "sim/scenario/trajectory_registry.h"
#include "sim/scenario/yaml_reader.h"

namespace wmr {
namespace {

// The most control instants at which the reference is checked against the command
// limits: over a longer horizon every k-th one is, so that the check costs no more for a
// longer run (which may have up to kMaxPhysicsSteps control periods).
constexpr double kMaxReferenceChecks = 1e5;

/// The node of a top-level key that the schema has already read.
YAML::Node node_of(const YAML::Node& document, const char* key) {
  for (const auto& entry : document) {
    if (entry.first.Scalar() == key) return entry.second;
  }
  return document;
}

/// Checks that need more than one section, after every key was read.
void check_across_sections(const YAML::Node& document, const std::filesystem::path& file,
                           const Scenario& sc, const ScenarioLoadOptions& options) {
  const double steps = sc.duration / sc.physics.dt;
  const YAML::Node duration_node = node_of(document, "duration");
  if (steps < 1.0) throw_at(file, duration_node, "duration", "must be at least one physics.dt");
  if (steps > kMaxPhysicsSteps && !options.allow_huge_runs) {
    throw_at(file, duration_node, "duration",
             "asks for " + readable_text(steps) + " physics steps, more than " +
                 readable_text(kMaxPhysicsSteps) + "; pass --allow-huge to run it anyway");
  }
  const UncertaintyConfig nominal;
  if (sc.mode == PlantMode::kKinematic &&
      (sc.uncertainty.wheel_radius_scale != nominal.wheel_radius_scale ||
       sc.uncertainty.track_width_scale != nominal.track_width_scale ||
       sc.uncertainty.mass_scale != nominal.mass_scale)) {
    throw_at(file, node_of(document, "uncertainty"), "uncertainty",
             "applies to the physics model only (the kinematic model is the nominal robot); "
             "use mode: physics");
  }
  if (sc.mode == PlantMode::kKinematic) {
    for (const char* key : {"terrain", "obstacles", "disturbances"}) {
      if (document[key]) {
        throw_at(file, node_of(document, key), key,
                 "applies to the physics model only (the kinematic model has no ground or "
                 "forces); use mode: physics");
      }
    }
  }
  if (sc.controller.period > sc.duration) {
    throw_at(file, node_of(node_of(document, "controller"), "period"), "controller.period",
             "must not exceed duration");
  }

  const TrajectoryEntry& trajectory = *trajectory_registry().find(sc.trajectory.type);
  if (trajectory.end_time) {
    // A relative slack of 1e-9 lets a path that ends exactly at the duration pass, even
    // when its end came from a difference of large times.
    const double end = trajectory.end_time(sc.trajectory.parameters);
    if (end < sc.duration * (1.0 - 1e-9)) {
      throw_at(file, node_of(node_of(document, "trajectory"), trajectory.end_key.c_str()),
               "trajectory." + trajectory.end_key,
               "the path ends at t = " + readable_text(end) +
                   " s, before duration = " + readable_text(sc.duration) + " s");
    }
  }
  const double horizon = std::min(sc.duration, trajectory.repeat_period(sc.trajectory.parameters));
  const double stride =
      std::max(1.0, std::ceil(horizon / sc.controller.period / kMaxReferenceChecks));
  const auto peaks =
      reference_peaks(*trajectory.make(sc.trajectory.start, sc.trajectory.parameters), horizon,
                      stride * sc.controller.period);
  if (!reference_within_limits(peaks, sc.controller.limits)) {
    throw_at(file, node_of(document, "trajectory"), "trajectory",
             "the reference exceeds the command limits (peak speed " +
                 readable_text(peaks.u_r_max) + " m/s at t = " + readable_text(peaks.t_u_max) +
                 " s against v = " + readable_text(sc.controller.limits.v_max) +
                 ", peak turn rate " + readable_text(peaks.w_r_max) +
                 " rad/s at t = " + readable_text(peaks.t_w_max) +
                 " s against w = " + readable_text(sc.controller.limits.w_max) + ")");
  }

  // Frames are only made on request, but a request for this many (or none) is never meant.
  const double frames = sc.duration * sc.render.fps;
  const YAML::Node render = node_of(document, "render");
  if (frames < 1.0) {
    throw_at(file, render["fps"] ? render["fps"] : render, "render.fps",
             "gives no frame in duration = " + readable_text(sc.duration) +
                 " s; must be at least 1 / duration");
  }
  if (sc.render.camera == CameraMode::kFixed) {
    const auto& eye = sc.render.camera_position;
    const auto& target = sc.render.camera_target;
    const double dx = target[0] - eye[0], dy = target[1] - eye[1], dz = target[2] - eye[2];
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    // The view's up is +z: a camera on its target, or looking straight up or down, has
    // no image plane and renders blank frames.
    if (!(std::hypot(dx, dy) > 1e-9 * distance) || !(distance > 0.0)) {
      throw_at(file, render["camera_target"] ? render["camera_target"] : render,
               "render.camera_target",
               distance > 0.0 ? "the fixed camera looks straight up or down (the view's up is "
                                "+z); move camera_position sideways"
                              : "is the fixed camera's position");
    }
  }
  if (frames > kMaxPhysicsSteps && !options.allow_huge_runs) {
    throw_at(file, render["fps"] ? render["fps"] : render, "render.fps",
             "asks for " + readable_text(frames) + " frames over the duration, more than " +
                 readable_text(kMaxPhysicsSteps) + "; pass --allow-huge to run it anyway");
  }
  // Last: a run refused for its log is one whose other settings were fine.
  const double rows = log_rows(sc.duration, sc.physics.dt, sc.controller.period, sc.log.rate);
  const double log_bytes = estimated_log_bytes(rows);
  if (log_bytes > kMaxLogBytes && !options.allow_huge_runs) {
    const YAML::Node log = node_of(document, "log");
    throw_at(file, log["rate"] ? log["rate"] : duration_node, log["rate"] ? "log.rate" : "duration",
             "the log would take about " + readable_text(std::round(log_bytes / (1ull << 30))) +
                 " GiB (" + std::to_string(std::llround(rows)) + " rows), more than " +
                 readable_text(kMaxLogBytes / (1ull << 30)) +
                 " GiB; pass --allow-huge to write it anyway");
  }
}

// The scenario of `text` with `overrides` applied; an error placed at the override that
// caused it.
Scenario parse_overridden(const std::string& text, const std::filesystem::path& file,
                          const std::vector<ScenarioOverride>& overrides,
                          const ScenarioLoadOptions& options) {
  YAML::Node document = parse_yaml_document(text, file, "scenario");
  if (!document.IsMap()) throw_at(file, document, "", "expected a map of scenario keys");
  std::vector<KeyPath> keys;
  const auto override_error = [&](const std::string& key, std::string message,
                                  std::optional<std::string> value) {
    return InputError(InputLocation{file, 0, 0, options.override_label + key, std::move(message),
                                    std::move(value)});
  };
  for (const ScenarioOverride& o : overrides) {
    const std::optional<KeyPath> key = split_key_path(o.key);
    if (!key) {
      throw override_error(o.key, "expected a scenario key path such as physics.dt", o.key);
    }
    if (const std::optional<KeyPathProblem> problem = scenario_key_problem(key->components)) {
      throw override_error(o.key, problem->message, problem->component);
    }
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw override_error(o.key, "not a YAML value: " + e.msg, o.value);
    }
    const std::string problem = set_at_key_path(document, *key, value);
    if (!problem.empty()) throw override_error(o.key, problem, o.value);
    keys.push_back(*key);
  }
  YAML::Emitter emitter;
  emitter << document;
  try {
    return parse_scenario(emitter.c_str(), file, options);
  } catch (const InputError& e) {
    // An overridden value has no place in the file: name the override instead.
    const std::optional<InputLocation>& where = e.location();
    if (where && !where->key_path.empty()) {
      for (std::size_t i = keys.size(); i-- > 0;) {
        if (!key_path_covers(keys[i].loader_path, where->key_path)) continue;
        throw override_error(
            overrides[i].key +
                (where->key_path == keys[i].loader_path ? std::string() : ": " + where->key_path),
            where->message, where->value);
      }
    }
    // Not an override's own key: the file's error (with its true line) if the file
    // alone fails too, else the overrides' consequence, without a line of the file.
    parse_scenario(text, file, options);
    if (!where) throw;
    throw InputError(InputLocation{file, 0, 0, where->key_path,
                                   where->message + " once the overrides are applied",
                                   where->value});
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const ScenarioLoadOptions& options) {
  const YAML::Node document = parse_yaml_document(text, file, "scenario");
  Scenario sc;
  sc.source = file;
  scenario_root_schema().read(document, file, sc);
  const PlantMode file_mode = sc.mode;
  if (options.mode_override) sc.mode = *options.mode_override;
  // Kinematic runs default to the paper's ideal pose feedback, physics runs to what a
  // robot has: encoder odometry.
  if (!document["feedback"]) {
    sc.feedback =
        sc.mode == PlantMode::kKinematic ? FeedbackSource::kGroundTruth : FeedbackSource::kOdometry;
    if (sc.mode != file_mode) {
      // Never silently: the same file now runs on other feedback.
      warn(file.string() + ": --mode " + to_string(sc.mode) + " also makes the feedback " +
           to_string(sc.feedback) + " (the " + to_string(file_mode) + " mode's is " +
           to_string(file_mode == PlantMode::kKinematic ? FeedbackSource::kGroundTruth
                                                        : FeedbackSource::kOdometry) +
           "); set feedback: in the scenario to keep one");
    }
  }
  check_across_sections(document, file, sc, options);
  const RobotLoadOptions robot_options{sc.drive_joints, sc.package_paths, sc.robot_args};
  try {
    sc.robot = options.robot_cache != nullptr
                   ? options.robot_cache->get(sc.robot_file, robot_options)
                   : load_robot_model(sc.robot_file, robot_options);
  } catch (const UnknownXacroArgError& e) {
    // Placed at the arg's name in the scenario, which is what to fix.
    for (const auto& entry : document["robot_args"]) {
      if (entry.first.Scalar() == e.arg()) {
        throw_at(file, entry.first, "robot_args." + e.arg(), e.what());
      }
    }
    throw;
  }
  for (const auto& [link, mu] : sc.physics.link_friction) {
    if (sc.robot.urdf->getLink(link)) continue;
    const YAML::Node node = document["physics"]["link_friction"][link];
    throw_at(file, node, "physics.link_friction." + link,
             "no link named '" + link + "' in " + sc.robot_file.string());
  }
  for (std::size_t i = 0; i < sc.disturbances.size(); ++i) {
    const std::string& link = sc.disturbances[i].link;
    if (link.empty() || sc.robot.urdf->getLink(link)) continue;
    throw_at(file, document["disturbances"][i]["link"],
             "disturbances[" + std::to_string(i) + "].link",
             "no link named '" + link + "' in " + sc.robot_file.string());
  }
  return sc;
}

ParameterValues law_gains_with(const std::string& law, const ParameterValues& base,
                               const std::vector<ScenarioOverride>& settings,
                               const std::string& origin) {
  const ControllerEntry& entry = *controller_registry().find(law);
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& [name, value] : base.entries()) node[name] = value;
  for (const ScenarioOverride& s : settings) {
    try {
      node[s.key] = YAML::Load(s.value);
    } catch (const YAML::Exception& e) {
      throw InputError(
          InputLocation{origin, 0, 0, law + "." + s.key, "not a YAML value: " + e.msg, s.value});
    }
  }
  try {
    YamlMap map(node, law, origin);
    PathParameters values;
    read_parameters(map, gains_with_defaults(entry), values);
    map.finish();
    return values;
  } catch (const InputError& e) {
    // The values were given on the command line: no line of a file to point at.
    const std::optional<InputLocation>& where = e.location();
    if (!where) throw;
    throw InputError(InputLocation{origin, 0, 0, where->key_path, where->message, where->value});
  }
}

std::optional<std::string> declared_scenario_name(const std::filesystem::path& file,
                                                  const std::vector<ScenarioOverride>& overrides) {
  try {
    const YAML::Node document = parse_yaml_document(read_text_file(file), file, "scenario");
    if (!document.IsMap()) return std::nullopt;
    YAML::Node name = document["name"];
    for (const ScenarioOverride& o : overrides) {
      if (o.key == "name") name = YAML::Load(o.value);
    }
    if (!name) return std::nullopt;
    return as_plain_name(file, name, "name");
  } catch (const std::exception&) {  // InputError or YAML's: load_scenario says which
    return std::nullopt;
  }
}

Scenario load_scenario(const std::filesystem::path& file, const ScenarioLoadOptions& options) {
  return parse_scenario(read_text_file(file), file, options);
}

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<ScenarioOverride>& overrides,
                       const ScenarioLoadOptions& options) {
  const std::string text = read_text_file(file);
  if (overrides.empty()) return parse_scenario(text, file, options);
  Scenario scenario = parse_overridden(text, file, overrides, options);
  scenario.overrides = overrides;
  return scenario;
}

}  // namespace wmr
