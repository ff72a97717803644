#include "sim/robot/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/io/text_file.h"
#include "sim/io/utf8.h"
#include "sim/io/warning.h"
#include "sim/robot/mesh_locator.h"
#include "sim/robot/urdf_document.h"
#include "sim/robot/xacro_expander.h"

namespace wmr {
namespace {

/// Collects urdfdom's parse errors so they can be reported in one line.
class CapturingOutputHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) {
      first_error_ = text;
    }
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
  t.rotate(Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z));
  return t;
}

/// Pose of a link's frame in the root link's frame with every joint at zero.
Eigen::Isometry3d link_in_root(const urdf::Link& link) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (const urdf::Link* l = &link; l->parent_joint; l = l->getParent().get()) {
    t = to_isometry(l->parent_joint->parent_to_joint_origin_transform) * t;
  }
  return t;
}

void check_inertial(const UrdfDocument& document, const urdf::Link& link) {
  if (!link.inertial) return;  // a massless frame; its body's mass is checked below
  const std::string where = document.at("link", link.name) + "link '" + link.name + "': ";
  const urdf::Inertial& in = *link.inertial;
  if (!std::isfinite(in.mass) || in.mass <= 0.0) {
    throw InputError(where + "inertial.mass: must be > 0 (got " + readable_text(in.mass) + ")");
  }
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!tensor.allFinite()) {
    throw InputError(where + "inertial.inertia: must be finite");
  }
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(tensor).eigenvalues();
  // Principal moments of a real body are positive and obey the triangle inequality
  // I_a + I_b >= I_c; a relative slack of 1e-9 admits rounding in the file.
  const double slack = 1e-9 * moments.cwiseAbs().maxCoeff();
  const bool positive = moments.minCoeff() > 0.0;
  const bool triangle = moments(0) + moments(1) >= moments(2) - slack;
  if (!positive || !triangle) {
    throw InputError(where +
                     "inertial.inertia: not physically valid: principal moments must be > 0 and "
                     "obey I_a + I_b >= I_c (got " +
                     readable_text(moments(0)) + ", " + readable_text(moments(1)) + ", " +
                     readable_text(moments(2)) + ")");
  }
}

/// Mass of the body `link` heads: it and every link fixed to it, recursively.
double body_mass(const urdf::Link& link) {
  double mass = link.inertial ? link.inertial->mass : 0.0;
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    if (joint->type != urdf::Joint::FIXED) continue;
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      if (child->name == joint->child_link_name) mass += body_mass(*child);
    }
  }
  return mass;
}

/// Every body (the root, and each link a moving joint turns) needs mass, which may sit on
/// links fixed to it: base_footprint -> base_link, the ROS convention.
void check_body_masses(const UrdfDocument& document, const urdf::ModelInterface& model) {
  for (const auto& [name, link] : model.links_) {
    const bool heads_body = !link->parent_joint || link->parent_joint->type != urdf::Joint::FIXED;
    if (!heads_body || body_mass(*link) > 0.0) continue;
    throw InputError(document.at("link", name) + "link '" + name +
                     "': inertial: missing (every moving link needs mass and inertia, on it or on "
                     "a link fixed to it)");
  }
}

/// URDF joint tags the simulation does not model are refused rather than ignored:
/// floating and planar joints, <mimic>, and position limits (a <limit lower upper> range)
/// on a moving joint, none of which the multibody enforces. <limit effort velocity> is
/// used on drive joints (motor sizing) and means nothing on a passive joint, which has no
/// motor; <dynamics damping friction> is simulated (UrdfMultibody).
void check_joint_tags(const UrdfDocument& document, const urdf::ModelInterface& model) {
  for (const auto& [name, joint] : model.joints_) {
    const std::string where = document.at("joint", name) + "joint '" + name + "': ";
    if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR) {
      throw InputError(where +
                       "floating and planar joints are not simulated (use fixed, "
                       "continuous, revolute or prismatic)");
    }
    if (joint->mimic) {
      throw InputError(where +
                       "<mimic> is not simulated (each moving joint turns freely or "
                       "is driven)");
    }
    const bool limited =
        joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC;
    if (limited && joint->limits && joint->limits->lower < joint->limits->upper) {
      throw InputError(where + "<limit lower upper> is not simulated (got " +
                       readable_text(joint->limits->lower) + " to " +
                       readable_text(joint->limits->upper) +
                       "); declare the joint continuous, or fixed");
    }
  }
}

/// urdfdom drops a <visual> or <collision> it cannot read (a material without a name, for
/// one) with only a console message: a part missing from the parsed model is refused with
/// that message, never simulated without it.
void check_every_part_parsed(const UrdfDocument& document, const urdf::ModelInterface& model,
                             const std::string& urdfdom_error) {
  for (const auto& [name, link] : model.links_) {
    for (const bool collision : {false, true}) {
      const std::size_t parsed =
          collision ? link->collision_array.size() : link->visual_array.size();
      if (parsed == document.parts(name, collision)) continue;
      throw InputError(document.at("link", name) + "link '" + name + "': a <" +
                       (collision ? "collision" : "visual") + "> urdfdom could not read: " +
                       (urdfdom_error.empty() ? "no reason given" : urdfdom_error));
    }
  }
}

/// Drops every zero-size box, cylinder or sphere from the parsed model (urdfdom keeps a
/// link's <visual>s and <collision>s in file order) and says so in `warnings`: the
/// renderer and the collider builder then never see it.
void drop_degenerate_geometry(const UrdfDocument& document, urdf::ModelInterface& model,
                              std::vector<std::string>& warnings) {
  const std::vector<DegenerateGeometry>& found = document.degenerate_geometry();
  for (const DegenerateGeometry& geometry : found) {
    warnings.push_back(document.at_line(geometry.line) + "link '" + geometry.link + "': <" +
                       (geometry.collision ? "collision" : "visual") + "> " + geometry.element +
                       ": zero size, skipped (it draws and collides nothing)");
  }
  // Last first, so that each index still names its element.
  for (auto it = found.rbegin(); it != found.rend(); ++it) {
    const urdf::LinkSharedPtr link = model.links_.at(it->link);
    const std::size_t count =
        it->collision ? link->collision_array.size() : link->visual_array.size();
    if (it->index >= count) throw std::logic_error("urdfdom dropped a <visual> or <collision>");
    if (it->collision) {
      link->collision_array.erase(link->collision_array.begin() +
                                  static_cast<std::ptrdiff_t>(it->index));
      link->collision = link->collision_array.empty() ? nullptr : link->collision_array.front();
    } else {
      link->visual_array.erase(link->visual_array.begin() + static_cast<std::ptrdiff_t>(it->index));
      link->visual = link->visual_array.empty() ? nullptr : link->visual_array.front();
    }
  }
}

/// A drive wheel must hang from the chassis: every joint between it and the root fixed.
void check_wheel_hangs_from_chassis(const UrdfDocument& document, const urdf::Joint& drive,
                                    const urdf::ModelInterface& model) {
  for (urdf::LinkConstSharedPtr link = model.getLink(drive.parent_link_name);
       link && link->parent_joint; link = link->getParent()) {
    if (link->parent_joint->type == urdf::Joint::FIXED) continue;
    throw InputError(document.at("joint", drive.name) + "joint '" + drive.name +
                     "': a drive wheel must hang from the chassis (its parent link '" +
                     drive.parent_link_name + "' is moved by joint '" + link->parent_joint->name +
                     "')");
  }
}

/// Reads every <mesh> the document names: resolved, a regular file of at most
/// kMaxMeshFileBytes, and readable by assimp.
std::vector<RobotMesh> read_meshes(const UrdfDocument& document, MeshLocator& locator) {
  std::map<std::filesystem::path, std::shared_ptr<const MeshPoints>> read;
  std::vector<RobotMesh> meshes;
  for (const MeshElement& element : document.meshes()) {
    const std::string where = document.at_line(element.line) + "link '" + element.link +
                              "': mesh '" + element.uri + "': ";
    const MeshLocator::Result located = locator.locate(element.uri);
    if (!located.file) throw InputError(where + located.why_not);
    const std::filesystem::path file = located.file->lexically_normal();
    if (const std::optional<std::string> refused = locator.refusal(file)) {
      throw InputError(where + *refused);
    }
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
      throw InputError(where + "no such file: " + file.string());
    if (!std::filesystem::is_regular_file(file, ec)) {
      throw InputError(where + "not a regular file: " + file.string());
    }
    const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(where + "cannot read " + file.string() + ": " + ec.message());
    if (bytes > kMaxMeshFileBytes) {
      throw InputError(where + "larger than " + std::to_string(kMaxMeshFileBytes >> 20) +
                       " MiB: " + file.string() + " (" + std::to_string(bytes) + " bytes)");
    }
    if (!element.collision) {
      // A visual mesh is parsed by the renderer only (assimp is slow on large OBJ files,
      // and a headless run never draws it); here its bytes must be there to read.
      std::ifstream in(file, std::ios::binary);
      char first = 0;
      if (!in || (bytes > 0 && !in.read(&first, 1))) {
        throw InputError(where + "cannot read " + file.string());
      }
      if (bytes == 0) throw InputError(where + "empty file: " + file.string());
      meshes.push_back({element.link, element.line, element.uri, file, false, nullptr});
      continue;
    }
    auto& points = read[file];
    if (!points) {
      try {
        points = read_mesh_points(file);
      } catch (const std::runtime_error& error) {
        throw InputError(where + "cannot read " + file.string() + ": " + error.what());
      }
    }
    meshes.push_back({element.link, element.line, element.uri, file, true, points});
  }
  return meshes;
}

/// Radius of a drive wheel's contact geometry: its first collider, a cylinder, a sphere,
/// or a mesh (its farthest point from the joint axis, scaled and placed by the URDF).
double wheel_radius_of(const UrdfDocument& lines, const RobotModel& model, const urdf::Link& wheel,
                       const urdf::Joint& joint) {
  for (const auto& collision : wheel.collision_array) {
    if (!collision || !collision->geometry) continue;
    const urdf::Geometry& geometry = *collision->geometry;
    if (geometry.type == urdf::Geometry::CYLINDER) {
      return static_cast<const urdf::Cylinder&>(geometry).radius;
    }
    if (geometry.type == urdf::Geometry::SPHERE) {
      return static_cast<const urdf::Sphere&>(geometry).radius;
    }
    if (geometry.type == urdf::Geometry::MESH) {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      const Eigen::Isometry3d pose = to_isometry(collision->origin);
      const Eigen::Vector3d axis =
          Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z).normalized();
      double radius = 0.0;
      for (const Eigen::Vector3d& p : model.mesh(wheel.name, mesh.filename, true).points->points) {
        const Eigen::Vector3d q = pose * scale.cwiseProduct(p);
        radius = std::max(radius, (q - q.dot(axis) * axis).norm());
      }
      return radius;
    }
  }
  throw InputError(lines.at("link", wheel.name) + "link '" + wheel.name +
                   "': collision: a drive wheel needs a cylinder, sphere or mesh collider");
}

const urdf::Joint& drive_joint(const std::filesystem::path& file, const UrdfDocument& lines,
                               const urdf::ModelInterface& model, const std::string& name,
                               const char* side) {
  const auto found = model.joints_.find(name);
  if (found == model.joints_.end() || !found->second) {
    std::string names;
    for (const auto& [joint_name, joint] : model.joints_) {
      names += (names.empty() ? "" : ", ") + joint_name;
    }
    throw InputError(file.string() + ": drive_joints." + side + ": no joint named '" + name +
                     "' (got joints: " + (names.empty() ? "none" : names) + ")");
  }
  const urdf::Joint& joint = *found->second;
  if (joint.type != urdf::Joint::CONTINUOUS && joint.type != urdf::Joint::REVOLUTE) {
    throw InputError(lines.at("joint", name) + "joint '" + name +
                     "': a drive joint must be continuous or revolute");
  }
  return joint;
}

/// Moment of inertia about the joint axis (through the link origin) of a link and the
/// links fixed to it [kg m^2]: a^T R I R^T a + m |d - (d.a) a|^2 per part (parallel axes).
double axial_inertia(const urdf::Link& link, const Eigen::Isometry3d& link_in_wheel,
                     const Eigen::Vector3d& axis) {
  double inertia = 0.0;
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    const Eigen::Isometry3d frame = link_in_wheel * to_isometry(in.origin);
    Eigen::Matrix3d tensor;
    tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d a = frame.linear().transpose() * axis;
    const Eigen::Vector3d d = frame.translation();
    inertia += a.dot(tensor * a) + in.mass * (d - d.dot(axis) * axis).squaredNorm();
  }
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    if (joint->type != urdf::Joint::FIXED) continue;
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      if (child->name != joint->child_link_name) continue;
      inertia += axial_inertia(
          *child, link_in_wheel * to_isometry(joint->parent_to_joint_origin_transform), axis);
    }
  }
  return inertia;
}

/// Lowest point (least z) of a link's collision geometry in the root link frame [m].
std::optional<double> lowest_point(const RobotModel& model, const urdf::Link& link,
                                   const Eigen::Isometry3d& link_pose) {
  std::optional<double> lowest;
  const auto take = [&lowest](double z) { lowest = lowest ? std::min(*lowest, z) : z; };
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    const Eigen::Isometry3d pose = link_pose * to_isometry(collision->origin);
    const urdf::Geometry& geometry = *collision->geometry;
    if (geometry.type == urdf::Geometry::BOX) {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(geometry).dim;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local((corner & 1 ? 0.5 : -0.5) * d.x,
                                    (corner & 2 ? 0.5 : -0.5) * d.y,
                                    (corner & 4 ? 0.5 : -0.5) * d.z);
        take((pose * local).z());
      }
    } else if (geometry.type == urdf::Geometry::CYLINDER) {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      const double axis_z = std::abs(pose.linear()(2, 2));
      take(pose.translation().z() - axis_z * 0.5 * cylinder.length -
           cylinder.radius * std::sqrt(std::max(0.0, 1.0 - axis_z * axis_z)));
    } else if (geometry.type == urdf::Geometry::SPHERE) {
      take(pose.translation().z() - static_cast<const urdf::Sphere&>(geometry).radius);
    } else if (geometry.type == urdf::Geometry::MESH) {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      for (const Eigen::Vector3d& p : model.mesh(link.name, mesh.filename, true).points->points) {
        take((pose * scale.cwiseProduct(p)).z());
      }
    }
  }
  return lowest;
}

/// Links fixed to the root's body whose collision geometry reaches within
/// max(3 mm, r / 10) of the ground the drive wheels stand on: what the chassis rests on besides its
/// wheels, i.e. a ball or skid caster drawn as a box, cylinder or sphere; each with its
/// lowest point's height above that ground [m] (< 0: below it).
std::map<std::string, double> fixed_casters(const RobotModel& model,
                                            const urdf::ModelInterface& urdf) {
  std::map<std::string, double> casters;
  const double ground = model.axle_centre.z();
  std::vector<const urdf::Link*> pending{urdf.getRoot().get()};
  while (!pending.empty()) {
    const urdf::Link* link = pending.back();
    pending.pop_back();
    const std::optional<double> lowest = lowest_point(model, *link, link_in_root(*link));
    const double reach = std::max(0.003, 0.1 * model.wheel_radius);
    if (lowest && *lowest < ground + reach) casters[link->name] = *lowest - ground;
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      if (joint->type != urdf::Joint::FIXED) continue;
      pending.push_back(urdf.getLink(joint->child_link_name).get());
    }
  }
  return casters;
}

/// The joint that turns `link` with the links fixed to it: the first non-fixed joint up
/// the tree, or null when the link is fixed to the root.
const urdf::Joint* joint_turning(const urdf::Link& link) {
  for (const urdf::Link* l = &link; l->parent_joint; l = l->getParent().get()) {
    if (l->parent_joint->type != urdf::Joint::FIXED) return l->parent_joint.get();
  }
  return nullptr;
}

/// Gazebo's mu1 lies along a wheel's rolling direction and mu2 along its axle. A link with
/// mu1 != mu2 that no axle turns (fixed to the chassis, or on a prismatic joint) has no
/// such direction: it takes the smaller both ways, with a warning. A drive wheel with a zero
/// coefficient is warned about: it cannot drive (mu1 0) or holds no line (mu2 0).
void orient_link_friction(const UrdfDocument& document, const urdf::ModelInterface& urdf,
                          RobotModel& model) {
  const std::vector<std::string> drive_joints = model.all_drive_joints();
  for (auto& [link, friction] : model.link_friction) {
    const std::string where = document.at("link", link) + "link '" + link + "': <gazebo> mu1 " +
                              readable_text(friction.mu1) + ", mu2 " + readable_text(friction.mu2);
    const urdf::Joint* joint = joint_turning(*urdf.getLink(link));
    const bool axled = joint != nullptr && (joint->type == urdf::Joint::CONTINUOUS ||
                                            joint->type == urdf::Joint::REVOLUTE);
    if (friction.mu1 != friction.mu2 && !axled) {
      const double lower = std::min(friction.mu1, friction.mu2);
      warn(where + ": no axle turns it to orient mu1 along (its rolling direction), so " +
           readable_text(lower) + " both ways");
      friction = {lower, lower};
    }
    const bool drive_wheel = joint != nullptr && std::find(drive_joints.begin(), drive_joints.end(),
                                                           joint->name) != drive_joints.end();
    if (drive_wheel && friction.mu1 == 0.0) {
      warn(where +
           ": a drive wheel with mu1 0 has no grip along its rolling direction and "
           "cannot drive the robot");
    } else if (drive_wheel && friction.mu2 == 0.0) {
      warn(where +
           ": a drive wheel with mu2 0 has no grip along its axle and slides sideways "
           "freely");
    }
  }
}

struct DriveWheel {
  const urdf::Joint* joint;
  Eigen::Vector3d pivot;  // in the root link frame [m]
  double radius;          // [m]
};

}  // namespace

const RobotMesh& RobotModel::mesh(const std::string& link, const std::string& uri,
                                  bool collision) const {
  for (const RobotMesh& m : meshes) {
    if (m.link == link && m.uri == uri && m.collision == collision) return m;
  }
  throw std::logic_error("mesh '" + uri + "' of link '" + link + "' was not read at load");
}

std::vector<std::string> RobotModel::all_drive_joints() const {
  std::vector<std::string> out = drive_joints.left;
  out.insert(out.end(), drive_joints.right.begin(), drive_joints.right.end());
  return out;
}

RobotModel load_robot_model(const std::filesystem::path& urdf_file,
                            const RobotLoadOptions& options) {
  return parse_robot_model(read_text_file(urdf_file), urdf_file, options);
}

RobotModel parse_robot_model(const std::string& xml, const std::filesystem::path& urdf_file,
                             const RobotLoadOptions& options) {
  if (const auto bad = first_invalid_utf8(xml)) {
    throw InputError(urdf_file.string() + ":" + line_and_column(xml, *bad) +
                     ": not valid UTF-8 text");
  }
  // One package search for $(find) and package:// alike.
  MeshLocator locator(options.package_paths, urdf_file);
  std::optional<XacroExpansion> expansion;
  if (is_xacro(xml, urdf_file)) {
    expansion = expand_xacro(xml, urdf_file, options.xacro_args, locator);
  }
  for (const auto& given : options.xacro_args) {
    const std::string& arg = given.first;
    if (!expansion) {
      throw UnknownXacroArgError(
          arg, urdf_file.string() + ": not xacro, so it takes no arg '" + arg + "'");
    }
    const std::vector<std::string>& known = expansion->arg_names;
    if (std::find(known.begin(), known.end(), arg) != known.end()) continue;
    std::string declared;
    for (const std::string& name : known) declared += (declared.empty() ? "" : ", ") + name;
    throw UnknownXacroArgError(arg, urdf_file.string() + ": no <xacro:arg name=\"" + arg +
                                        "\"> (it declares " +
                                        (declared.empty() ? "none" : declared) + ")");
  }
  const std::string& urdf_xml = expansion ? expansion->xml : xml;
  const UrdfDocument document(urdf_xml, urdf_file,
                              expansion ? expansion->line_origins : std::vector<std::string>{});

  CapturingOutputHandler capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(urdf_xml);
  console_bridge::restorePreviousOutputHandler();
  if (!parsed) {
    const std::string why =
        capture.first_error().empty() ? "not a valid URDF" : capture.first_error();
    throw InputError(urdf_file.string() + ": invalid URDF: " + why);
  }

  check_every_part_parsed(document, *parsed, capture.first_error());
  for (const auto& [name, link] : parsed->links_) check_inertial(document, *link);
  check_body_masses(document, *parsed);
  check_joint_tags(document, *parsed);

  RobotModel model;
  drop_degenerate_geometry(document, *parsed, model.warnings);
  model.name = parsed->getName();
  model.source = urdf_file;
  if (expansion) model.xacro_files = expansion->files_read;
  model.drive_joints = options.drive_joints;
  model.meshes = read_meshes(document, locator);
  for (const auto& [link, friction] : document.gazebo_friction()) {
    if (!parsed->getLink(link)) {
      throw InputError(document.at_line(friction.line) + "<gazebo reference=\"" + link +
                       "\">: no link named '" + link + "'");
    }
    model.link_friction[link] = {friction.mu1, friction.mu2};
  }

  // The drive wheels of each side.
  std::map<std::string, const char*> seen;
  const auto side_wheels = [&](const std::vector<std::string>& names, const char* side) {
    if (names.empty()) {
      throw InputError(urdf_file.string() + ": drive_joints." + side + ": names no joint");
    }
    std::vector<DriveWheel> wheels;
    for (const std::string& name : names) {
      if (const auto [it, fresh] = seen.emplace(name, side); !fresh) {
        throw InputError(urdf_file.string() + ": drive_joints." + side + ": joint '" + name +
                         "' is already a drive joint (in drive_joints." + it->second + ")");
      }
      const urdf::Joint& joint = drive_joint(urdf_file, document, *parsed, name, side);
      check_wheel_hangs_from_chassis(document, joint, *parsed);
      const urdf::Link& wheel = *parsed->getLink(joint.child_link_name);
      const Eigen::Isometry3d pose = link_in_root(wheel);
      const Eigen::Vector3d axis =
          pose.linear() * Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z).normalized();
      // Within 0.8 deg of the y axis: published files write rpy="1.57" for pi/2.
      if (!(std::abs(axis.y()) > 1.0 - 1e-4)) {
        throw InputError(document.at("joint", name) + "joint '" + name +
                         "': axis: a drive wheel must turn about the robot's y axis (left-right; "
                         "got " +
                         readable_text(axis.x()) + " " + readable_text(axis.y()) + " " +
                         readable_text(axis.z()) + " in the root link's frame)");
      }
      const double radius = wheel_radius_of(document, model, wheel, joint);
      if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw InputError(document.at("link", wheel.name) + "link '" + wheel.name +
                         "': collision: a drive wheel needs a positive radius (got " +
                         readable_text(radius) + ")");
      }
      wheels.push_back({&joint, pose.translation(), radius});
      const double inertia =
          axial_inertia(wheel, Eigen::Isometry3d::Identity(),
                        Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z).normalized());
      model.wheel_inertia =
          model.wheel_inertia > 0.0 ? std::min(model.wheel_inertia, inertia) : inertia;
      if (joint.limits && joint.limits->effort > 0.0) {
        model.joint_effort_limit[name] = joint.limits->effort;
      }
      if (joint.limits && joint.limits->velocity > 0.0) {
        model.joint_velocity_limit[name] = joint.limits->velocity;
      }
    }
    return wheels;
  };
  const std::vector<DriveWheel> left = side_wheels(options.drive_joints.left, "left");
  const std::vector<DriveWheel> right = side_wheels(options.drive_joints.right, "right");

  model.wheel_radius = left.front().radius;
  for (const DriveWheel& wheel : left) {
    for (const DriveWheel& other : right) {
      if (std::abs(wheel.radius - other.radius) > 1e-6 * model.wheel_radius ||
          std::abs(wheel.radius - model.wheel_radius) > 1e-6 * model.wheel_radius) {
        throw InputError(urdf_file.string() + ": drive wheels must share one radius (joint '" +
                         wheel.joint->name + "': " + readable_text(wheel.radius) + " m, joint '" +
                         other.joint->name + "': " + readable_text(other.radius) + " m)");
      }
    }
  }

  const auto mean_pivot = [](const std::vector<DriveWheel>& wheels) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const DriveWheel& wheel : wheels) sum += wheel.pivot;
    return Eigen::Vector3d(sum / static_cast<double>(wheels.size()));
  };
  const Eigen::Vector3d left_centre = mean_pivot(left);
  const Eigen::Vector3d right_centre = mean_pivot(right);
  const Eigen::Vector3d centre = 0.5 * (left_centre + right_centre);
  model.axle_centre = Eigen::Vector3d(centre.x(), centre.y(), centre.z() - model.wheel_radius);
  model.track_width = left_centre.y() - right_centre.y();
  const auto check_side = [&](const std::vector<DriveWheel>& wheels, double sign, const char* side,
                              const char* other) {
    for (const DriveWheel& wheel : wheels) {
      const double lateral = wheel.pivot.y() - centre.y();
      if (sign * lateral > 0.0) continue;
      throw InputError(document.at("joint", wheel.joint->name) + "joint '" + wheel.joint->name +
                       "' is listed in drive_joints." + side +
                       " but its origin is on the robot's " + other +
                       " (y = " + readable_text(lateral) +
                       " m from the axle centre; +y is left): swap drive_joints.left and .right");
    }
  };
  check_side(left, 1.0, "left", "right");
  check_side(right, -1.0, "right", "left");
  if (!(model.track_width > 0.0) || !std::isfinite(model.track_width)) {
    throw InputError(urdf_file.string() +
                     ": drive-wheel joints must be a finite, non-zero distance apart (got " +
                     readable_text(model.track_width) + " m)");
  }

  orient_link_friction(document, *parsed, model);
  model.fixed_caster_height = fixed_casters(model, *parsed);
  for (const auto& [caster, height] : model.fixed_caster_height)
    model.fixed_casters.push_back(caster);

  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const auto& [name, link] : parsed->links_) {
    if (!link->inertial) continue;
    const Eigen::Isometry3d com = link_in_root(*link) * to_isometry(link->inertial->origin);
    model.total_mass += link->inertial->mass;
    weighted += link->inertial->mass * com.translation();
  }
  model.centre_of_mass = weighted / model.total_mass;
  model.urdf = std::move(parsed);
  return model;
}

}  // namespace wmr
