#include "sim/scenario_loader.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include "controller/reference_limits_check.h"
#include "sim/input_error.h"
#include "sim/metrics.h"
#include "sim/text_file.h"
#include "sim/trajectory_factory.h"
#include "sim/yaml_reader.h"

namespace wmr {
namespace {

std::string number_text(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

/// Reads typed, validated values out of one YAML map.
class Section {
 public:
  Section(const YAML::Node& node, const std::string& path, const std::filesystem::path& file)
      : map_(node, path, file) {}

  /// A finite number; `check` returns an error text for a bad value, or "".
  double number(const std::string& key, const std::function<std::string(double)>& check) {
    const YAML::Node node = map_.required(key);
    return checked(node, key, check);
  }
  void number(const std::string& key, double& value,
              const std::function<std::string(double)>& check) {
    if (auto node = map_.optional(key)) value = checked(*node, key, check);
  }
  void integer(const std::string& key, int& value, long long min, long long max) {
    if (auto node = map_.optional(key)) {
      const long long v = as_integer(map_.file(), *node, map_.path_of(key));
      if (v < min || v > max) {
        throw_at(map_.file(), *node, map_.path_of(key),
                 "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
      }
      value = static_cast<int>(v);
    }
  }
  void boolean(const std::string& key, bool& value) {
    if (auto node = map_.optional(key)) value = as_bool(map_.file(), *node, map_.path_of(key));
  }
  std::size_t choice(const std::string& key, const std::vector<std::string>& choices) {
    return as_choice(map_.file(), map_.required(key), map_.path_of(key), choices);
  }
  std::optional<std::size_t> optional_choice(const std::string& key,
                                             const std::vector<std::string>& choices) {
    if (auto node = map_.optional(key)) {
      return as_choice(map_.file(), *node, map_.path_of(key), choices);
    }
    return std::nullopt;
  }
  std::vector<double> list(const YAML::Node& node, const std::string& key, std::size_t size) {
    return as_number_list(map_.file(), node, map_.path_of(key), size);
  }
  bool has(const std::string& key) const { return map_.has(key); }
  YAML::Node required(const std::string& key) { return map_.required(key); }
  std::optional<YAML::Node> optional(const std::string& key) { return map_.optional(key); }
  std::string path_of(const std::string& key) const { return map_.path_of(key); }
  const std::filesystem::path& file() const { return map_.file(); }
  const YAML::Node& node() const { return map_.node(); }
  void finish() const { map_.finish(); }

 private:
  double checked(const YAML::Node& node, const std::string& key,
                 const std::function<std::string(double)>& check) {
    const double value = as_finite_number(map_.file(), node, map_.path_of(key));
    const std::string problem = check(value);
    if (!problem.empty()) throw_at(map_.file(), node, map_.path_of(key), problem);
    return value;
  }

  YamlMap map_;
};

const auto positive = [](double v) { return v > 0.0 ? "" : std::string("must be > 0"); };
const auto non_negative = [](double v) { return v >= 0.0 ? "" : std::string("must be >= 0"); };
const auto any_number = [](double) { return std::string(); };
const auto non_zero = [](double v) { return v != 0.0 ? "" : std::string("must not be 0"); };
const auto probability = [](double v) {
  return v >= 0.0 && v < 1.0 ? "" : std::string("must be in [0, 1)");
};

Pose2 read_pose(Section& parent, const YAML::Node& node, const std::string& key) {
  const std::vector<double> v = parent.list(node, key, 3);
  return {v[0], v[1], v[2]};
}

void read_physics(const YAML::Node& node, PhysicsConfig& physics,
                  const std::filesystem::path& file) {
  Section s(node, "physics", file);
  physics.dt = s.number("dt", positive);
  s.number("ground_friction", physics.ground_friction, non_negative);
  if (auto patches = s.optional("friction_patches")) {
    if (!patches->IsSequence())
      throw_at(file, *patches, "physics.friction_patches", "expected a list");
    for (std::size_t i = 0; i < patches->size(); ++i) {
      const std::string path = "physics.friction_patches[" + std::to_string(i) + "]";
      Section p((*patches)[i], path, file);
      const YAML::Node x_node = p.required("x");
      const YAML::Node y_node = p.required("y");
      const std::vector<double> x = p.list(x_node, "x", 2);
      const std::vector<double> y = p.list(y_node, "y", 2);
      if (!(x[0] < x[1])) throw_at(file, x_node, path + ".x", "expected [min, max] with min < max");
      if (!(y[0] < y[1])) throw_at(file, y_node, path + ".y", "expected [min, max] with min < max");
      FrictionPatch patch{x[0], x[1], y[0], y[1], 0.0};
      patch.friction = p.number("friction", non_negative);
      p.finish();
      physics.friction_patches.push_back(patch);
    }
  }
  s.finish();
}

void read_motors(const YAML::Node& node, MotorConfig& m, const std::filesystem::path& file) {
  Section s(node, "motors", file);
  s.number("resistance", m.resistance, positive);
  s.number("inductance", m.inductance, non_negative);
  s.number("torque_constant", m.torque_constant, positive);
  s.number("back_emf_constant", m.back_emf_constant, positive);
  s.number("gear_ratio", m.gear_ratio, positive);
  s.number("supply_voltage", m.supply_voltage, positive);
  s.number("current_limit", m.current_limit, positive);
  s.number("viscous_friction", m.viscous_friction, non_negative);
  s.number("coulomb_friction", m.coulomb_friction, non_negative);
  s.number("driver_rate", m.driver_rate, positive);
  s.number("driver_kp", m.driver_kp, non_negative);
  s.number("driver_ki", m.driver_ki, non_negative);
  s.finish();
}

PayloadConfig read_payload(const YAML::Node& node, const std::filesystem::path& file) {
  Section s(node, "payload", file);
  PayloadConfig payload;
  payload.mass = s.number("mass", positive);
  const std::vector<double> position = s.list(s.required("position"), "position", 3);
  std::copy(position.begin(), position.end(), payload.position.begin());
  if (auto inertia_node = s.optional("inertia")) {
    const std::vector<double> inertia = s.list(*inertia_node, "inertia", 3);
    for (std::size_t i = 0; i < 3; ++i) {
      if (inertia[i] < 0.0) {
        throw_at(file, (*inertia_node)[i], "payload.inertia[" + std::to_string(i) + "]",
                 "must be >= 0");
      }
    }
    if (inertia[0] + inertia[1] < inertia[2] || inertia[1] + inertia[2] < inertia[0] ||
        inertia[0] + inertia[2] < inertia[1]) {
      throw_at(file, *inertia_node, "payload.inertia",
               "principal moments must obey I_a + I_b >= I_c");
    }
    std::copy(inertia.begin(), inertia.end(), payload.inertia.begin());
  }
  s.finish();
  return payload;
}

TrajectoryConfig read_trajectory(const YAML::Node& node, const std::filesystem::path& file) {
  Section s(node, "trajectory", file);
  TrajectoryConfig t;
  t.type = static_cast<TrajectoryType>(s.choice("type", {"line", "circle", "figure_eight"}));
  if (auto start = s.optional("start")) t.start = read_pose(s, *start, "start");
  switch (t.type) {
    case TrajectoryType::kLine:
      t.speed = s.number("speed", positive);
      break;
    case TrajectoryType::kCircle:
      t.speed = s.number("speed", positive);
      t.angular_speed = s.number("angular_speed", non_zero);
      break;
    case TrajectoryType::kFigureEight:
      t.half_width = s.number("half_width", positive);
      t.period = s.number("period", positive);
      break;
  }
  s.finish();
  return t;
}

void read_gains(const YAML::Node& node, ControllerConfig& c, const std::filesystem::path& file) {
  Section s(node, "controller.gains", file);
  switch (c.type) {
    case ControllerType::kImprovedSmc: {
      ImprovedSlidingModeGains& g = c.improved_smc;
      g.c = s.number("c", non_negative);
      g.k = s.number("k", non_negative);
      g.eps1 = s.number("eps1", non_negative);
      g.eps2 = s.number("eps2", non_negative);
      g.h1 = s.number("h1", non_negative);
      g.h2 = s.number("h2", non_negative);
      s.number("lookahead", g.lookahead, any_number);
      s.number("denominator_min", g.denominator_min, positive);
      break;
    }
    case ControllerType::kClassicSmc: {
      ClassicSlidingModeGains& g = c.classic_smc;
      g.eps1 = s.number("eps1", non_negative);
      g.eps2 = s.number("eps2", non_negative);
      g.h1 = s.number("h1", non_negative);
      g.h2 = s.number("h2", non_negative);
      s.number("boundary_layer", g.boundary_layer, non_negative);
      s.number("lookahead", g.lookahead, any_number);
      s.number("denominator_min", g.denominator_min, positive);
      break;
    }
    case ControllerType::kKanayama: {
      KanayamaGains& g = c.kanayama;
      g.kx = s.number("kx", non_negative);
      g.ky = s.number("ky", non_negative);
      g.ktheta = s.number("ktheta", non_negative);
      break;
    }
  }
  s.finish();
}

ControllerConfig read_controller(const YAML::Node& node, const std::filesystem::path& file,
                                 double dt, YAML::Node& period_node) {
  Section s(node, "controller", file);
  ControllerConfig c;
  c.type =
      static_cast<ControllerType>(s.choice("type", {"improved_smc", "classic_smc", "kanayama"}));
  period_node = s.required("period");
  c.period = as_finite_number(file, period_node, "controller.period");
  const double ratio = c.period / dt;
  const double steps = std::round(ratio);
  if (!(c.period > 0.0) || steps < 1.0 || std::abs(ratio - steps) > 1e-6 * ratio) {
    throw_at(file, period_node, "controller.period",
             "must be a positive multiple of physics.dt = " + number_text(dt));
  }
  read_gains(s.required("gains"), c, file);
  if (auto limits = s.optional("limits")) {
    Section l(*limits, "controller.limits", file);
    l.number("v", c.limits.v_max, positive);
    l.number("w", c.limits.w_max, positive);
    double wheel = 0.0;
    if (l.has("wheel")) {
      l.number("wheel", wheel, positive);
      c.wheel_speed_limit = wheel;
    }
    l.finish();
  }
  s.finish();
  return c;
}

void read_encoders(const YAML::Node& node, EncoderConfig& e, const std::filesystem::path& file) {
  Section s(node, "encoders", file);
  s.integer("ppr", e.pulses_per_revolution, 1, 1 << 24);
  s.boolean("quadrature", e.quadrature);
  s.number("noise_counts", e.noise_counts, non_negative);
  s.number("missed_count_probability", e.missed_count_probability, probability);
  s.finish();
}

void read_render(const YAML::Node& node, RenderConfig& r, const std::filesystem::path& file) {
  Section s(node, "render", file);
  s.integer("width", r.width, 16, 8192);
  s.integer("height", r.height, 16, 8192);
  s.number("fps", r.fps, positive);
  if (auto camera = s.optional_choice("camera", {"follow", "top", "fixed"})) {
    r.camera = static_cast<CameraMode>(*camera);
  }
  if (auto eye = s.optional("camera_position")) {
    const auto v = s.list(*eye, "camera_position", 3);
    std::copy(v.begin(), v.end(), r.camera_position.begin());
  }
  if (auto target = s.optional("camera_target")) {
    const auto v = s.list(*target, "camera_target", 3);
    std::copy(v.begin(), v.end(), r.camera_target.begin());
  }
  s.finish();
}

std::vector<MetricExpectation> read_expect(const YAML::Node& node,
                                           const std::filesystem::path& file) {
  YamlMap map(node, "expect", file);
  std::vector<MetricExpectation> out;
  const auto& names = metric_names();
  for (const auto& entry : node) {
    const std::string metric = entry.first.Scalar();
    const std::string path = "expect." + metric;
    if (std::find(names.begin(), names.end(), metric) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw_at(file, entry.first, path, "unknown metric, expected one of " + known);
    }
    map.optional(metric);
    Section bounds(entry.second, path, file);
    MetricExpectation e{metric, std::nullopt, std::nullopt};
    if (auto max = bounds.optional("max")) e.max = as_finite_number(file, *max, path + ".max");
    if (auto min = bounds.optional("min")) e.min = as_finite_number(file, *min, path + ".min");
    bounds.finish();
    if (!e.max && !e.min) throw_at(file, entry.second, path, "expected {max: X} and/or {min: Y}");
    if (e.max && e.min && *e.min > *e.max) {
      throw_at(file, entry.second, path, "min must not exceed max");
    }
    out.push_back(e);
  }
  map.finish();
  return out;
}

/// Time after which the reference repeats its speeds: peaks found within it hold for
/// any duration (a line's speeds never change: one control period will do).
double repeat_period(const TrajectoryConfig& t) {
  switch (t.type) {
    case TrajectoryType::kLine:
      return 0.0;
    case TrajectoryType::kCircle:
      return 2.0 * std::numbers::pi / std::abs(t.angular_speed);
    case TrajectoryType::kFigureEight:
      return t.period;
  }
  return 0.0;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const ScenarioLoadOptions& options) {
  const YAML::Node document = parse_yaml_document(text, file, "scenario");
  Section root(document, "", file);
  Scenario sc;
  sc.source = file;
  sc.name = as_plain_name(file, root.required("name"), "name");

  if (auto mode = root.optional_choice("mode", {"kinematic", "physics"})) {
    sc.mode = static_cast<PlantMode>(*mode);
  }
  if (options.mode_override) sc.mode = *options.mode_override;

  const YAML::Node duration_node = root.required("duration");
  sc.duration = root.number("duration", positive);
  if (auto seed = root.optional("seed")) {
    const long long value = as_integer(file, *seed, "seed");
    if (value < 0) throw_at(file, *seed, "seed", "must be >= 0");
    sc.seed = static_cast<std::uint64_t>(value);
  }

  read_physics(root.required("physics"), sc.physics, file);
  if (auto motors = root.optional("motors")) read_motors(*motors, sc.motors, file);
  if (auto payload = root.optional("payload")) sc.payload = read_payload(*payload, file);

  const double steps = sc.duration / sc.physics.dt;
  if (steps < 1.0) throw_at(file, duration_node, "duration", "must be at least one physics.dt");
  if (steps > kMaxPhysicsSteps && !options.allow_huge_runs) {
    throw_at(file, duration_node, "duration",
             "asks for " + number_text(steps) + " physics steps, more than " +
                 number_text(kMaxPhysicsSteps) + "; pass --allow-huge to run it anyway");
  }

  const YAML::Node trajectory_node = root.required("trajectory");
  sc.trajectory = read_trajectory(trajectory_node, file);
  sc.initial_pose = read_pose(root, root.required("initial_pose"), "initial_pose");
  if (auto velocity = root.optional("initial_velocity")) {
    const auto v = root.list(*velocity, "initial_velocity", 2);
    sc.initial_velocity = {v[0], v[1]};
  }
  YAML::Node period_node;
  sc.controller = read_controller(root.required("controller"), file, sc.physics.dt, period_node);
  if (sc.controller.period > sc.duration) {
    throw_at(file, period_node, "controller.period", "must not exceed duration");
  }

  const auto peaks =
      reference_peaks(*make_reference_trajectory(sc.trajectory),
                      std::min(sc.duration, repeat_period(sc.trajectory)), sc.controller.period);
  if (!reference_within_limits(peaks, sc.controller.limits)) {
    throw_at(file, trajectory_node, "trajectory",
             "the reference exceeds the command limits (peak speed " + number_text(peaks.u_r_max) +
                 " m/s at t = " + number_text(peaks.t_u_max) +
                 " s against v = " + number_text(sc.controller.limits.v_max) + ", peak turn rate " +
                 number_text(peaks.w_r_max) + " rad/s at t = " + number_text(peaks.t_w_max) +
                 " s against w = " + number_text(sc.controller.limits.w_max) + ")");
  }

  // Kinematic runs default to the paper's ideal pose feedback, physics runs to what a
  // robot has: encoder odometry.
  sc.feedback =
      sc.mode == PlantMode::kKinematic ? FeedbackSource::kGroundTruth : FeedbackSource::kOdometry;
  if (auto feedback = root.optional_choice("feedback", {"ground_truth", "odometry"})) {
    sc.feedback = static_cast<FeedbackSource>(*feedback);
  }
  if (auto encoders = root.optional("encoders")) read_encoders(*encoders, sc.encoders, file);
  if (auto log = root.optional("log")) {
    Section l(*log, "log", file);
    if (auto rate = l.optional_choice("rate", {"control", "physics"})) {
      sc.log.rate = static_cast<LogRate>(*rate);
    }
    l.finish();
  }
  if (auto render = root.optional("render")) {
    read_render(*render, sc.render, file);
    // Frames are only made on request, but a request for this many is never meant.
    const double frames = sc.duration * sc.render.fps;
    if (frames > kMaxPhysicsSteps && !options.allow_huge_runs) {
      const YAML::Node& block = *render;
      throw_at(file, block["fps"] ? block["fps"] : block, "render.fps",
               "asks for " + number_text(frames) + " frames over the duration, more than " +
                   number_text(kMaxPhysicsSteps) + "; pass --allow-huge to run it anyway");
    }
  }
  if (auto metrics = root.optional("metrics")) {
    Section m(*metrics, "metrics", file);
    m.number("settling_tolerance", sc.metrics.settling_tolerance, positive);
    m.finish();
  }
  if (auto expect = root.optional("expect")) sc.expect = read_expect(*expect, file);

  if (auto joints = root.optional("drive_joints")) {
    Section j(*joints, "drive_joints", file);
    sc.drive_joints.left = as_string(file, j.required("left"), "drive_joints.left");
    sc.drive_joints.right = as_string(file, j.required("right"), "drive_joints.right");
    j.finish();
  }
  const YAML::Node robot_node = root.required("robot");
  const std::string robot_text = as_string(file, robot_node, "robot");
  sc.robot_file = file.parent_path() / robot_text;
  std::error_code ec;
  if (!std::filesystem::exists(sc.robot_file, ec)) {
    throw_at(file, robot_node, "robot", "no such file: " + sc.robot_file.string());
  }
  if (!std::filesystem::is_regular_file(sc.robot_file, ec)) {
    throw_at(file, robot_node, "robot", "not a regular file: " + sc.robot_file.string());
  }
  root.finish();

  sc.robot = options.robot_cache != nullptr
                 ? options.robot_cache->get(sc.robot_file, sc.drive_joints)
                 : load_robot_model(sc.robot_file, sc.drive_joints);
  return sc;
}

Scenario load_scenario(const std::filesystem::path& file, const ScenarioLoadOptions& options) {
  return parse_scenario(read_text_file(file), file, options);
}

}  // namespace wmr
