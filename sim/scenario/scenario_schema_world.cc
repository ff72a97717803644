// The world's sections: physics with its friction patches, the terrain (and reading a
// heightfield's image), obstacles and disturbances.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/scenario/height_map_file.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_schema_keys.h"

namespace wmr {

using scenario_schema_detail::read_positive_numbers;
using scenario_schema_detail::section_key;

namespace {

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

}  // namespace

namespace scenario_schema_detail {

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

/// `obstacles`: each box within kMaxGroundExtent of the origin.
void read_obstacles(const YAML::Node& node, const std::string& path,
                    const std::filesystem::path& file, Scenario& s) {
  s.physics.obstacles = read_section_list(node, path, file, obstacle_schema());
  for (std::size_t i = 0; i < s.physics.obstacles.size(); ++i) {
    const ObstacleConfig& box = s.physics.obstacles[i];
    const std::string entry = path + "[" + std::to_string(i) + "]";
    check_ground_extent(file, node[i]["size"], entry + ".size", box.size.data(), 3);
    check_ground_extent(file, node[i]["position"], entry + ".position", box.position.data(), 3);
  }
}

}  // namespace scenario_schema_detail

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
                  })
          .choice("collision", &PhysicsConfig::collision, {"direct", "bullet"},
                  "how the robot's contacts with the ground are found: directly (default; a "
                  "plane's and a sphere's on a heightfield in closed form, no broadphase) or by "
                  "Bullet's generic pipeline; the same contact points, kept to compare with");
  return schema;
}

}  // namespace wmr
