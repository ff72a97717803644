#include "sim/scenario/scenario_schema.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/run/metrics.h"
#include "sim/scenario/controller_registry.h"
#include "sim/scenario/height_map_file.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr {
namespace {

using Reader = StructSchema<Scenario>::Reader;

/// A key whose value is a section of its own; optional ones default to that
/// section's defaults unless `default_text` says otherwise.
KeyDoc section_key(std::string name, std::string section, std::string doc, std::string type = "map",
                   std::string default_text = "its defaults") {
  return KeyDoc{
      std::move(name),   std::move(type), "", std::move(default_text), "", std::move(doc), "", 0,
      std::move(section)};
}

KeyDoc string_key(std::string name, std::string doc) {
  return KeyDoc{std::move(name), "string", "", "", "", std::move(doc)};
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

/// [min, max] with min < max, into two fields.
void read_interval(const YAML::Node& node, const std::string& path,
                   const std::filesystem::path& file, double& min, double& max) {
  const std::vector<double> v = as_number_list(file, node, path, 2);
  if (!(v[0] < v[1])) throw_at(file, node, path, "expected [min, max] with min < max");
  min = v[0];
  max = v[1];
}

void read_friction_patches(const YAML::Node& node, const std::string& path,
                           const std::filesystem::path& file, PhysicsConfig& physics) {
  if (!node.IsSequence()) throw_at(file, node, path, "expected a list");
  for (std::size_t i = 0; i < node.size(); ++i) {
    FrictionPatch patch{0.0, 0.0, 0.0, 0.0, 0.0};
    friction_patch_schema().read(node[i], path + "[" + std::to_string(i) + "]", file, patch);
    physics.friction_patches.push_back(patch);
  }
}

void read_payload_inertia(const YAML::Node& node, const std::string& path,
                          const std::filesystem::path& file, PayloadConfig& payload) {
  const std::vector<double> inertia = as_number_list(file, node, path, 3);
  for (std::size_t i = 0; i < 3; ++i) {
    if (inertia[i] < 0.0) {
      throw_at(file, node[i], path + "[" + std::to_string(i) + "]", "must be >= 0");
    }
  }
  if (inertia[0] + inertia[1] < inertia[2] || inertia[1] + inertia[2] < inertia[0] ||
      inertia[0] + inertia[2] < inertia[1]) {
    throw_at(file, node, path, "principal moments must obey I_a + I_b >= I_c");
  }
  std::copy(inertia.begin(), inertia.end(), payload.inertia.begin());
}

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

/// A map as written, on one line: how a plugin's parameters are shown after "got".
std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

/// True for a name outputs can use as a folder: not empty, no slash, not . or ..
bool is_plain_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string_view::npos;
}

/// `library` and `parameters` of a plugin law: the library is opened and one law built
/// from the parameters, so that a plugin that cannot run them is bad input here.
/// `map` is the controller map; finish() has already rejected unknown keys.
void load_plugin(const YamlMap& map, const YAML::Node& library_node,
                 const std::optional<YAML::Node>& parameters_node, PluginControllerConfig& plugin) {
  const std::filesystem::path& file = map.file();
  const std::string library_path = map.path_of("library");
  std::error_code ec;
  if (!std::filesystem::exists(plugin.library, ec)) {
    throw_at(file, library_node, library_path, "no such file: " + plugin.library.string());
  }
  if (!std::filesystem::is_regular_file(plugin.library, ec)) {
    throw_at(file, library_node, library_path, "not a regular file: " + plugin.library.string());
  }
  try {
    plugin.loaded = ControllerPluginLibrary::open(plugin.library);
  } catch (const PluginLoadError& e) {
    throw_at(file, library_node, library_path, e.what());
  }
  std::optional<std::string> rejected;
  try {
    plugin.law_name = std::string(plugin.loaded->make(plugin.parameters)->name());
  } catch (const std::exception& e) {
    // Copied while the library, which may own the exception's type, is still loaded.
    rejected = e.what();
  }
  if (rejected) {
    const YAML::Node& at = parameters_node ? *parameters_node : map.node();
    InputLocation where{file,
                        0,
                        0,
                        map.path_of("parameters"),
                        "rejected by " + plugin.library.filename().string() + ": " + *rejected,
                        parameters_node ? flow_text(*parameters_node) : "none"};
    if (!at.Mark().is_null()) {
      where.line = at.Mark().line + 1;
      where.column = at.Mark().column + 1;
    }
    throw InputError(where);
  }
  if (!is_plain_name(plugin.law_name)) {
    throw_at(file, library_node, library_path,
             "its law's name() must be a non-empty name without '/' (it returned \"" +
                 plugin.law_name + "\")");
  }
}

void read_controller(const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& scenario) {
  YamlMap map(node, path, file);
  ControllerConfig& c = scenario.controller;
  const ControllerRegistry& registry = controller_registry();
  std::vector<std::string> types = registry.names();
  types.push_back(kPluginControllerType);
  const std::size_t type = as_choice(file, map.required("type"), map.path_of("type"), types);
  c.type = types[type];
  const YAML::Node period_node = map.required("period");
  c.period = as_finite_number(file, period_node, map.path_of("period"));
  const double dt = scenario.physics.dt;
  const double ratio = c.period / dt;
  const double steps = std::round(ratio);
  if (!(c.period > 0.0) || steps < 1.0 || std::abs(ratio - steps) > 1e-6 * ratio) {
    throw_at(file, period_node, map.path_of("period"),
             "must be a positive multiple of physics.dt = " + readable_text(dt));
  }
  c.gains = ParameterValues{};
  c.plugin.reset();
  std::optional<YAML::Node> library_node, parameters_node;
  if (c.type == kPluginControllerType) {
    PluginControllerConfig& plugin = c.plugin.emplace();
    library_node = map.required("library");
    plugin.library = file.parent_path() / as_string(file, *library_node, map.path_of("library"));
    if ((parameters_node = map.optional("parameters"))) {
      YamlMap parameters(*parameters_node, map.path_of("parameters"), file);
      for (const auto& entry : *parameters_node) {
        const std::string name = entry.first.Scalar();
        const std::string key_path = parameters.path_of(name);
        if (name.empty()) throw_at(file, entry.first, key_path, "expected a parameter name");
        plugin.parameters.set(name, as_finite_number(file, *parameters.optional(name), key_path));
      }
      parameters.finish();
    }
  } else {
    YamlMap gains(map.required("gains"), map.path_of("gains"), file);
    PathParameters values;  // a law declares numbers only: its gains are the numbers read
    read_parameters(gains, registry.entries()[type].gains, values);
    c.gains = values;
    gains.finish();
  }
  if (auto limits = map.optional("limits")) controller_limits_schema().read(*limits, file, c);
  map.finish();
  if (c.plugin) load_plugin(map, *library_node, parameters_node, *c.plugin);
}

std::vector<MetricExpectation> read_expect(const YAML::Node& node, const std::string& path,
                                           const std::filesystem::path& file) {
  YamlMap map(node, path, file);
  std::vector<MetricExpectation> out;
  const auto& names = metric_names();
  for (const auto& entry : node) {
    const std::string metric = entry.first.Scalar();
    const std::string metric_path = map.path_of(metric);
    if (std::find(names.begin(), names.end(), metric) == names.end()) {
      throw_at(file, entry.first, metric_path, "unknown metric, expected one of " + joined(names));
    }
    map.optional(metric);
    YamlMap bounds(entry.second, metric_path, file);
    MetricExpectation e{metric, std::nullopt, std::nullopt};
    if (auto max = bounds.optional("max")) {
      e.max = as_finite_number(file, *max, metric_path + ".max");
    }
    if (auto min = bounds.optional("min")) {
      e.min = as_finite_number(file, *min, metric_path + ".min");
    }
    bounds.finish();
    if (!e.max && !e.min) {
      throw_at(file, entry.second, metric_path, "expected {max: X} and/or {min: Y}");
    }
    if (e.max && e.min && *e.min > *e.max) {
      throw_at(file, entry.second, metric_path, "min must not exceed max");
    }
    out.push_back(e);
  }
  map.finish();
  return out;
}

/// Each of values[0..count) of the list at `node` within kMaxGroundExtent in magnitude.
void check_ground_extent(const std::filesystem::path& file, const YAML::Node& node,
                         const std::string& path, const double* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (!(std::abs(values[i]) <= kMaxGroundExtent)) {
      const bool listed = node.IsSequence() && i < node.size();
      throw_at(file, listed ? node[i] : node, listed ? path + "[" + std::to_string(i) + "]" : path,
               "must be within " + readable_text(kMaxGroundExtent) + " m");
    }
  }
}

/// A list of exactly `count` numbers, each > 0, into out[0..count).
void read_positive_numbers(const YAML::Node& node, const std::string& path,
                           const std::filesystem::path& file, std::size_t count, double* out) {
  const std::vector<double> v = as_number_list(file, node, path, count);
  for (std::size_t i = 0; i < count; ++i) {
    if (!(v[i] > 0.0)) {
      throw_at(file, node[i], path + "[" + std::to_string(i) + "]", "must be > 0");
    }
    out[i] = v[i];
  }
}

/// Each entry of a list of sections, read by `schema` into a new T.
template <class T>
std::vector<T> read_section_list(const YAML::Node& node, const std::string& path,
                                 const std::filesystem::path& file, const StructSchema<T>& schema) {
  if (!node.IsSequence()) throw_at(file, node, path, "expected a list");
  std::vector<T> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    T entry{};
    schema.read(node[i], path + "[" + std::to_string(i) + "]", file, entry);
    out.push_back(entry);
  }
  return out;
}

/// `terrain`: the keys its type needs, and nothing else; a heightfield's image is read.
void read_terrain(const YAML::Node& node, const std::string& path,
                  const std::filesystem::path& file, TerrainConfig& terrain) {
  terrain_schema().read(node, path, file, terrain);
  using Type = TerrainConfig::Type;
  const std::vector<std::pair<const char*, Type>> keys{{"angle", Type::kSlope},
                                                       {"uphill", Type::kSlope},
                                                       {"file", Type::kHeightfield},
                                                       {"size", Type::kHeightfield},
                                                       {"max_height", Type::kHeightfield},
                                                       {"centre", Type::kHeightfield}};
  const char* type_name = terrain.type == Type::kSlope         ? "slope"
                          : terrain.type == Type::kHeightfield ? "heightfield"
                                                               : "flat";
  for (const auto& [key, type] : keys) {
    if (node[key] && terrain.type != type) {
      throw_at(file, node[key], path + "." + key,
               std::string("not a key of a ") + type_name + " terrain");
    }
  }
  const auto require = [&](const char* key) {
    if (!node[key]) {
      throw_at(file, node, path + "." + key,
               std::string("missing: a ") + type_name + " terrain needs it");
    }
  };
  if (terrain.type == Type::kSlope) {
    require("angle");
    if (terrain.angle > 1.2) throw_at(file, node["angle"], path + ".angle", "must be <= 1.2");
  }
  if (terrain.type != Type::kHeightfield) return;
  for (const char* key : {"file", "size", "max_height"}) require(key);
  check_ground_extent(file, node["size"], path + ".size", terrain.size.data(), 2);
  check_ground_extent(file, node["max_height"], path + ".max_height", &terrain.max_height, 1);
  if (node["centre"]) {
    check_ground_extent(file, node["centre"], path + ".centre", terrain.centre.data(), 2);
  }
  const YAML::Node file_node = node["file"];
  terrain.file = file.parent_path() / as_string(file, file_node, path + ".file");
  try {
    terrain.grid =
        std::make_shared<const HeightGrid>(read_height_map(terrain.file, terrain.max_height));
  } catch (const InputError& e) {
    throw_at(file, file_node, path + ".file", e.what());
  } catch (const std::runtime_error& e) {
    throw_at(file, file_node, path + ".file", terrain.file.string() + ": " + e.what());
  }
}

/// A disturbance's value key matches its type: force, torque, or stddev.
void read_disturbances(const YAML::Node& node, const std::string& path,
                       const std::filesystem::path& file, Scenario& s) {
  s.disturbances = read_section_list(node, path, file, disturbance_schema());
  using Type = DisturbanceConfig::Type;
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const YAML::Node entry = node[i];
    const std::string at = path + "[" + std::to_string(i) + "]";
    const DisturbanceConfig& d = s.disturbances[i];
    const char* needed = d.type == Type::kForce    ? "force"
                         : d.type == Type::kTorque ? "torque"
                                                   : "stddev";
    for (const char* key : {"force", "torque", "stddev", "correlation_time"}) {
      const bool belongs =
          std::string_view(key) == needed ||
          (d.type == Type::kRandomForce && std::string_view(key) == "correlation_time");
      if (entry[key] && !belongs) {
        throw_at(file, entry[key], at + "." + key,
                 "not a key of type " + entry["type"].Scalar() + " (it takes " + needed + ")");
      }
    }
    if (!entry[needed]) {
      throw_at(file, entry, at + "." + needed,
               "missing: type " + entry["type"].Scalar() + " needs it");
    }
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (d.stddev[axis] < 0.0) {
        throw_at(file, entry["stddev"][axis], at + ".stddev[" + std::to_string(axis) + "]",
                 "must be >= 0");
      }
    }
  }
}

}  // namespace

const StructSchema<TerrainConfig>& terrain_schema() {
  using T = TerrainConfig;
  static const auto schema =
      StructSchema<T>("terrain",
                      "the ground's shape (physics mode): flat, a slope, or a heightfield image; "
                      "friction stays physics.ground_friction and its patches")
          .choice("type", &T::type, {"flat", "slope", "heightfield"},
                  "the level plane z = 0, a tilted plane, or a grey-level height image")
          .number("angle", &T::angle, Bound::kNonNegative, "rad",
                  "slope: its inclination, at most 1.2 (required for a slope)")
          .number("uphill", &T::uphill, Bound::kAny, "rad",
                  "slope: the heading the ground rises towards (0: +x)")
          .custom({"file", "string", "", "required for a heightfield", "",
                   "heightfield: a PNG whose grey level is height (black 0, white max_height; "
                   "top row north, i.e. largest y), relative to the scenario file"},
                  [](const YAML::Node&, const std::string&, const std::filesystem::path&, T&) {})
          .custom(
              {"size", "list of 2 numbers", "m", "required for a heightfield", "> 0, at most 1e4",
               "heightfield: its extent along x and y", "", 2},
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 T& t) { read_positive_numbers(node, path, file, 2, t.size.data()); })
          .number("max_height", &T::max_height, Bound::kPositive, "m",
                  "heightfield: the height of white, at most 1e4 (required for a heightfield)")
          .numbers<2>("centre", &T::centre, "m",
                      "heightfield: the world point under its middle, within 1e4 of the origin");
  return schema;
}

const StructSchema<ObstacleConfig>& obstacle_schema() {
  using O = ObstacleConfig;
  static const auto schema =
      StructSchema<O>("obstacles[]",
                      "a static box on the ground: a step, a bump, or a ramp when pitched "
                      "(physics mode)")
          .custom(
              {"size", "list of 3 numbers", "m", "required", "> 0, at most 1e4",
               "edge lengths along the box's own x, y, z", "", 3},
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 O& o) { read_positive_numbers(node, path, file, 3, o.size.data()); },
              true)
          .numbers<3>("position", &O::position, "m",
                      "the box's centre in the world, within 1e4 of the origin", true)
          .numbers<3>("rpy", &O::rpy, "rad", "roll, pitch, yaw of the box (URDF order)")
          .optional_number("friction", &O::friction, Bound::kNonNegative, "-",
                           "its Coulomb coefficient; none: the ground's (patches included)");
  return schema;
}

const StructSchema<DisturbanceConfig>& disturbance_schema() {
  using D = DisturbanceConfig;
  static const auto schema =
      StructSchema<D>("disturbances[]",
                      "an external wrench on the robot (physics mode), logged as "
                      "disturbance_fx..disturbance_tz in the world frame")
          .custom(
              {"type", "choice", "", "", "one of force, torque, random_force",
               "a constant force, a constant torque, or seeded gusts (an Ornstein-Uhlenbeck "
               "process per axis)"},
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 D& d) {
                d.type = static_cast<D::Type>(
                    as_choice(file, node, path, {"force", "torque", "random_force"}));
              },
              true)
          .number("start", &D::start, Bound::kNonNegative, "s", "when it begins")
          .number("duration", &D::duration, Bound::kPositive, "s",
                  "how long it lasts (inf: to the end)")
          .numbers<3>("force", &D::value, "N", "type force: the force, at the centre of mass")
          .numbers<3>("torque", &D::value, "N m", "type torque: the torque")
          .numbers<3>("stddev", &D::stddev, "N",
                      "type random_force: each axis's standard deviation, >= 0")
          .number("correlation_time", &D::correlation_time, Bound::kPositive, "s",
                  "type random_force: how long a gust lasts")
          .choice("frame", &D::frame, {"world", "body"},
                  "the axes of force, torque and stddev: the world's, or the body's (turning "
                  "with it)")
          .custom(
              {"link", "string", "", "the base", "a link of the URDF",
               "the link it acts on, at the centre of mass of the body holding it (fixed "
               "joints merge a link into its parent's body)"},
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 D& d) { d.link = as_string(file, node, path); });
  return schema;
}

const StructSchema<FrictionPatch>& friction_patch_schema() {
  static const auto schema =
      StructSchema<FrictionPatch>("physics.friction_patches[]",
                                  "an axis-aligned rectangle of ground with its own friction")
          .custom(
              {"x", "[min, max]", "m", "", "min < max", "extent along world x"},
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 FrictionPatch& p) { read_interval(node, path, file, p.x_min, p.x_max); },
              true)
          .custom(
              {"y", "[min, max]", "m", "", "min < max", "extent along world y"},
              [](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 FrictionPatch& p) { read_interval(node, path, file, p.y_min, p.y_max); },
              true)
          .number("friction", &FrictionPatch::friction, Bound::kNonNegative, "-",
                  "Coulomb coefficient of the ground in the patch (later patches win)", true);
  return schema;
}

const StructSchema<PhysicsConfig>& physics_schema() {
  static const auto schema =
      StructSchema<PhysicsConfig>("physics", "the physics step and the ground")
          .number("dt", &PhysicsConfig::dt, Bound::kPositive, "s",
                  "physics step (the kinematic model's Euler step too)", true)
          .number("ground_friction", &PhysicsConfig::ground_friction, Bound::kNonNegative, "-",
                  "Coulomb coefficient of the ground (the contact's is its product with the "
                  "robot's 1.0)")
          .custom(section_key("friction_patches", "physics.friction_patches[]",
                              "rectangles of other friction", "list of maps", "none"),
                  read_friction_patches)
          .custom({"link_friction", "map of link: number", "-", "none", ">= 0",
                   "the robot side's coefficient per link (a contact uses its product with the "
                   "ground's); overrides the URDF's <gazebo reference><mu1>; others 1.0"},
                  [](const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, PhysicsConfig& physics) {
                    if (!node.IsMap()) throw_at(file, node, path, "expected a map of link: number");
                    for (const auto& entry : node) {
                      const std::string link = entry.first.IsScalar() ? entry.first.Scalar() : "";
                      if (link.empty()) throw_at(file, entry.first, path, "expected a link name");
                      const std::string key = path + "." + link;
                      const double mu = as_finite_number(file, entry.second, key);
                      if (mu < 0.0) throw_at(file, entry.second, key, "must be >= 0");
                      physics.link_friction[link] = mu;
                    }
                  });
  return schema;
}

const StructSchema<MotorConfig>& motors_schema() {
  using M = MotorConfig;
  static const auto schema =
      StructSchema<M>("motors",
                      "each drive wheel's DC motor with gearbox and its PI wheel-speed driver "
                      "(physics mode; equations in sim/drive/dc_motor.h and "
                      "wheel_speed_driver.h)")
          .number("resistance", &M::resistance, Bound::kPositive, "ohm", "armature resistance R")
          .number("inductance", &M::inductance, Bound::kNonNegative, "H",
                  "armature inductance L (0: the current is static)")
          .number("torque_constant", &M::torque_constant, Bound::kPositive, "N m/A",
                  "torque constant k_t")
          .number("back_emf_constant", &M::back_emf_constant, Bound::kPositive, "V s/rad",
                  "back-EMF constant k_e")
          .number("gear_ratio", &M::gear_ratio, Bound::kPositive, "-", "motor turns per wheel turn")
          .number("supply_voltage", &M::supply_voltage, Bound::kPositive, "V",
                  "limit on |armature voltage|")
          .number("current_limit", &M::current_limit, Bound::kPositive, "A",
                  "limit on |armature current| (sized to traction on the paper robot)")
          .number("viscous_friction", &M::viscous_friction, Bound::kNonNegative, "N m s/rad",
                  "viscous friction at the wheel")
          .number("coulomb_friction", &M::coulomb_friction, Bound::kNonNegative, "N m",
                  "Coulomb friction at the wheel")
          .number("driver_rate", &M::driver_rate, Bound::kPositive, "Hz",
                  "PI driver update rate (at most once per physics step)")
          .number("driver_kp", &M::driver_kp, Bound::kNonNegative, "V/(rad/s)",
                  "driver proportional gain on the wheel-speed error")
          .number("driver_ki", &M::driver_ki, Bound::kNonNegative, "V/rad",
                  "driver integral gain on the wheel-angle error")
          .number("dead_band", &M::dead_band, Bound::kNonNegative, "V",
                  "armature voltages below this in magnitude give none (an H-bridge's least "
                  "duty); larger ones pass as they are")
          .number("rotor_inertia", &M::rotor_inertia, Bound::kNonNegative, "kg m^2",
                  "rotor inertia J_r about the motor shaft; each drive wheel carries N^2 J_r "
                  "more about its axle");
  return schema;
}

const StructSchema<PayloadConfig>& payload_schema() {
  static const auto schema =
      StructSchema<PayloadConfig>("payload", "an extra mass rigidly attached to the chassis")
          .number("mass", &PayloadConfig::mass, Bound::kPositive, "kg", "its mass", true)
          .numbers<3>("position", &PayloadConfig::position, "m", "its centre of mass in base_link",
                      true)
          .custom({"inertia", "list of 3 numbers", "kg m^2", "[0, 0, 0]", ">= 0, I_a + I_b >= I_c",
                   "principal moments about its centre of mass", "", 3},
                  read_payload_inertia);
  return schema;
}

const StructSchema<ControllerConfig>& controller_limits_schema() {
  static const auto schema =
      StructSchema<ControllerConfig>("controller.limits",
                                     "limits on the command sent to the wheels")
          .number(
              "v", [](ControllerConfig& c) -> double& { return c.limits.v_max; }, Bound::kPositive,
              "m/s", "limit on |v| (paper section 3: 1.5)")
          .number(
              "w", [](ControllerConfig& c) -> double& { return c.limits.w_max; }, Bound::kPositive,
              "rad/s", "limit on |w| (paper section 3: 1.5)")
          .optional_number("wheel", &ControllerConfig::wheel_speed_limit, Bound::kPositive, "rad/s",
                           "limit on each wheel's speed set-point, scaling both to keep the "
                           "curvature")
          .number(
              "v_acceleration",
              [](ControllerConfig& c) -> double& { return c.rate_limits.v_acceleration; },
              Bound::kPositive, "m/s^2", "limit on the change of v per period / period")
          .number(
              "w_acceleration",
              [](ControllerConfig& c) -> double& { return c.rate_limits.w_acceleration; },
              Bound::kPositive, "rad/s^2", "limit on the change of w per period / period")
          .number(
              "v_jerk", [](ControllerConfig& c) -> double& { return c.rate_limits.v_jerk; },
              Bound::kPositive, "m/s^3", "limit on the change of v's acceleration per period")
          .number(
              "w_jerk", [](ControllerConfig& c) -> double& { return c.rate_limits.w_jerk; },
              Bound::kPositive, "rad/s^3", "limit on the change of w's acceleration per period");
  return schema;
}

const StructSchema<EncoderConfig>& encoders_schema() {
  using E = EncoderConfig;
  static const auto schema =
      StructSchema<E>("encoders", "the drive wheels' incremental encoders, read every period")
          .integer("ppr", &E::pulses_per_revolution, 1, 1 << 24, "pulses/rev",
                   "pulses per wheel revolution (paper section 3: 500)")
          .boolean("quadrature", &E::quadrature, "x4 decoding: four counts per pulse")
          .number("noise_counts", &E::noise_counts, Bound::kNonNegative, "counts",
                  "standard deviation of Gaussian jitter on each reading (seeded)")
          .number("missed_count_probability", &E::missed_count_probability, Bound::kProbability,
                  "-", "chance that one count step is lost for good (seeded)");
  return schema;
}

const StructSchema<UncertaintyConfig>& uncertainty_schema() {
  using U = UncertaintyConfig;
  const auto positive_pair = [](const YAML::Node& node, const std::string& path,
                                const std::filesystem::path& file, U& u) {
    read_positive_numbers(node, path, file, 2, u.wheel_radius_scale.data());
  };
  static const auto schema =
      StructSchema<U>("uncertainty",
                      "how the simulated robot differs from its URDF, which the controller and "
                      "odometry keep (each factor true / nominal; physics mode)")
          .custom({"wheel_radius_scale", "list of 2 numbers", "-", "[1, 1]", "> 0",
                   "left and right drive wheels' true radius / nominal", "", 2},
                  positive_pair)
          .number("track_width_scale", &U::track_width_scale, Bound::kPositive, "-",
                  "the drive joints' true lateral distance from the axle centre / nominal")
          .number("mass_scale", &U::mass_scale, Bound::kPositive, "-",
                  "every URDF link's true mass and inertia / nominal (a payload is not scaled)");
  return schema;
}

const StructSchema<CommunicationConfig>& communication_schema() {
  using C = CommunicationConfig;
  static const auto schema =
      StructSchema<C>(
          "communication",
          "the link from the controller to the wheel drivers (sim/run/command_channel.h)")
          .number("delay", &C::delay, Bound::kNonNegative, "s",
                  "transport delay of every command, a multiple of physics.dt")
          .number("drop_probability", &C::drop_probability, Bound::kProbability, "-",
                  "chance that a command is lost (seeded; the drivers hold the last one), < 1");
  return schema;
}

const StructSchema<LogConfig>& log_schema() {
  static const auto schema =
      StructSchema<LogConfig>("log", "what log.csv holds")
          .choice("rate", &LogConfig::rate, {"control", "physics"},
                  "one row per control period or per physics step (and always the last)");
  return schema;
}

const StructSchema<RenderConfig>& render_schema() {
  using R = RenderConfig;
  static const auto schema =
      StructSchema<R>("render", "frames and video, made with --frames or --video")
          .integer("width", &R::width, 16, 8192, "px", "frame width")
          .integer("height", &R::height, 16, 8192, "px", "frame height")
          .number("fps", &R::fps, Bound::kPositive, "1/s", "frames per simulated second")
          .choice("camera", &R::camera, {"follow", "top", "fixed"},
                  "behind the robot, above the whole path, or at camera_position")
          .numbers<3>("camera_position", &R::camera_position, "m", "the fixed camera's eye")
          .numbers<3>("camera_target", &R::camera_target, "m", "the fixed camera's target");
  return schema;
}

const StructSchema<MetricsConfig>& metrics_schema() {
  static const auto schema =
      StructSchema<MetricsConfig>("metrics", "how summary metrics are measured")
          .number("settling_tolerance", &MetricsConfig::settling_tolerance, Bound::kPositive, "m",
                  "position error that counts as settled (settling_time_s)");
  return schema;
}

const StructSchema<DriveJointNames>& drive_joints_schema() {
  // One joint name, or a list of them (skid steer: every driven joint of that side).
  const auto names = [](std::vector<std::string> DriveJointNames::*member) {
    return [member](const YAML::Node& node, const std::string& path,
                    const std::filesystem::path& file, DriveJointNames& joints) {
      std::vector<std::string>& out = joints.*member;
      out.clear();
      if (!node.IsSequence()) {
        out.push_back(as_string(file, node, path));
        return;
      }
      if (node.size() == 0) throw_at(file, node, path, "expected at least one joint name");
      for (std::size_t i = 0; i < node.size(); ++i) {
        out.push_back(as_string(file, node[i], path + "[" + std::to_string(i) + "]"));
      }
    };
  };
  static const auto schema =
      StructSchema<DriveJointNames>("drive_joints", "the URDF joints of the driven wheels")
          .custom({"left", "string or list of strings", "", "left_wheel_joint", "",
                   "left side's driven joint, or all of them (skid steer)"},
                  names(&DriveJointNames::left))
          .custom({"right", "string or list of strings", "", "right_wheel_joint", "",
                   "right side's driven joint, or all of them (skid steer)"},
                  names(&DriveJointNames::right));
  return schema;
}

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
                  [](const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& s) {
                    s.physics.obstacles = read_section_list(node, path, file, obstacle_schema());
                    for (std::size_t i = 0; i < s.physics.obstacles.size(); ++i) {
                      const ObstacleConfig& box = s.physics.obstacles[i];
                      const std::string entry = path + "[" + std::to_string(i) + "]";
                      check_ground_extent(file, node[i]["size"], entry + ".size", box.size.data(),
                                          3);
                      check_ground_extent(file, node[i]["position"], entry + ".position",
                                          box.position.data(), 3);
                    }
                  })
          .custom(section_key("disturbances", "disturbances[]",
                              "forces and torques on the robot over time", "list of maps", "none"),
                  read_disturbances)
          .custom(section_key("communication", "communication",
                              "delay and loss of commands on their way to the drivers"),
                  [](const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& s) {
                    communication_schema().read(node, file, s.communication);
                    const double ratio = s.communication.delay / s.physics.dt;
                    if (std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio)) {
                      throw_at(file, node["delay"], path + ".delay",
                               "must be a multiple of physics.dt = " + readable_text(s.physics.dt));
                    }
                    if (!(s.communication.drop_probability < 1.0)) {
                      throw_at(file, node["drop_probability"], path + ".drop_probability",
                               "must be < 1 (a link that loses every command)");
                    }
                  })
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
              string_key("robot", "the robot's URDF, relative to the scenario file"),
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
              true);
  return schema;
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

SectionDoc controller_section_doc() {
  std::vector<std::string> types = controller_registry().names();
  types.push_back(kPluginControllerType);
  return {"controller",
          "",
          "the tracking law: `type` picks a registered law, whose gains follow, or a plugin "
          "library's law (README.md, \"Bring your own controller\")",
          {KeyDoc{"type", "choice", "", "required", "one of " + joined(types),
                  "a registered law, or plugin"},
           KeyDoc{"period", "number", "s", "required", "a positive multiple of physics.dt",
                  "control period h (paper: 0.1)"},
           section_key("gains", "controller.gains", "a registered law's gains (below, per law)",
                       "map", "required unless plugin"),
           KeyDoc{"library", "string", "", "required for plugin", "",
                  "type plugin: the shared library built with WMRSIM_CONTROLLER_PLUGIN, "
                  "relative to the scenario file"},
           section_key("parameters", "controller.parameters",
                       "type plugin: the numbers its constructor reads", "map", "none"),
           section_key("limits", "controller.limits", "command limits")}};
}

SectionDoc controller_parameters_section_doc() {
  SectionDoc doc{"controller.parameters",
                 kPluginControllerType,
                 "any names, each a finite number, handed to the plugin's constructor as "
                 "wmr::PluginParameters in the order written; a missing or unsuitable one is "
                 "the plugin's to refuse (by throwing), which fails the load",
                 {KeyDoc{"NAME", "number", "", "none", "finite",
                         "what the plugin reads with p.number(\"NAME\") or "
                         "p.number(\"NAME\", default); sweepable as controller.parameters.NAME"}}};
  doc.any_key = true;
  return doc;
}

SectionDoc expect_section_doc() {
  return {"expect",
          "",
          "a map from a metric name (" + joined(metric_names()) +
              ") to its bounds; a run that misses one ends threshold_missed (exit 1)",
          {KeyDoc{"max", "number", "", "none", "", "the metric must be <= max"},
           KeyDoc{"min", "number", "", "none", "min <= max", "the metric must be >= min"}}};
}

}  // namespace wmr
