#include "sim/bullet/robot_model.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <sstream>

#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/io/text_file.h"
#include "sim/io/utf8.h"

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

/// Where each named <link> and <joint> of the URDF text starts, for messages.
class ElementLines {
 public:
  ElementLines(const std::filesystem::path& file, const tinyxml2::XMLDocument& document)
      : file_(file.string()) {
    const tinyxml2::XMLElement* robot = document.RootElement();
    for (const auto* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const char* name = e->Attribute("name");
      if (name != nullptr) lines_.emplace(std::string(e->Name()) + ":" + name, e->GetLineNum());
    }
  }
  /// "FILE:LINE: " of <tag name="name">, or "FILE: " when there is none.
  std::string at(const std::string& tag, const std::string& name) const {
    const auto found = lines_.find(tag + ":" + name);
    if (found == lines_.end()) return file_ + ": ";
    return file_ + ":" + std::to_string(found->second) + ": ";
  }

 private:
  std::string file_;
  std::map<std::string, int> lines_;
};

/// Parses the XML first, so that syntax errors are reported with their line.
void check_xml(const std::filesystem::path& file, const std::string& xml,
               tinyxml2::XMLDocument& document) {
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(file.string() + ":" + std::to_string(document.ErrorLineNum()) +
                     ": invalid XML: " + document.ErrorName());
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr || std::string(root->Name()) != "robot") {
    throw InputError(file.string() + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                     ": expected a <robot> root element (got " +
                     (root ? "<" + std::string(root->Name()) + ">" : std::string("no element")) +
                     ")");
  }
}

/// The link named by the single <tag link="..."/> child of a <joint>.
std::string joint_link(const std::filesystem::path& file, const tinyxml2::XMLElement& joint,
                       const char* tag) {
  const std::string where = file.string() + ":" + std::to_string(joint.GetLineNum()) + ": joint '" +
                            (joint.Attribute("name") ? joint.Attribute("name") : "") + "': " + tag;
  const tinyxml2::XMLElement* element = joint.FirstChildElement(tag);
  if (element == nullptr || element->Attribute("link") == nullptr) {
    throw InputError(where + ": missing <" + tag + " link=\"...\"/>");
  }
  if (element->NextSiblingElement(tag) != nullptr) {
    throw InputError(where + ": more than one <" + tag + ">");
  }
  return element->Attribute("link");
}

/// The joints must form a tree: each link the child of at most one joint, no joint
/// joining a link to itself, no cycle. Checked before urdfdom sees the model, whose
/// links would otherwise keep each other alive (and whose parents could be walked
/// forever).
void check_joint_tree(const std::filesystem::path& file, const tinyxml2::XMLDocument& document) {
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  const tinyxml2::XMLElement* robot = document.RootElement();
  for (const auto* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string parent = joint_link(file, *joint, "parent");
    const std::string child = joint_link(file, *joint, "child");
    const std::string where = file.string() + ":" + std::to_string(joint->GetLineNum()) +
                              ": joint '" +
                              (joint->Attribute("name") ? joint->Attribute("name") : "") + "': ";
    if (parent == child) throw InputError(where + "joins link '" + child + "' to itself");
    if (!parent_of.emplace(child, parent).second) {
      throw InputError(where + "link '" + child + "' already has a parent joint");
    }
  }
  for (const auto& [child, first_parent] : parent_of) {
    std::string link = first_parent;
    for (std::size_t hops = 0; parent_of.count(link) != 0; ++hops) {
      if (hops > parent_of.size()) {
        throw InputError(file.string() + ": joints form a cycle through link '" + child + "'");
      }
      link = parent_of.at(link);
    }
  }
}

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

void check_inertial(const ElementLines& lines, const urdf::Link& link) {
  const std::string where = lines.at("link", link.name) + "link '" + link.name + "': ";
  if (!link.inertial) {
    // A massless frame is fine when it is welded to its parent; a moving or root link
    // needs mass for the dynamics.
    if (link.parent_joint && link.parent_joint->type == urdf::Joint::FIXED) return;
    throw InputError(where + "inertial: missing (every moving link needs mass and inertia)");
  }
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

/// Radius of a drive wheel's contact geometry (its first cylinder or sphere collider).
double wheel_radius_of(const ElementLines& lines, const urdf::Link& wheel) {
  for (const auto& collision : wheel.collision_array) {
    if (!collision || !collision->geometry) continue;
    if (collision->geometry->type == urdf::Geometry::CYLINDER) {
      return static_cast<const urdf::Cylinder&>(*collision->geometry).radius;
    }
    if (collision->geometry->type == urdf::Geometry::SPHERE) {
      return static_cast<const urdf::Sphere&>(*collision->geometry).radius;
    }
  }
  throw InputError(lines.at("link", wheel.name) + "link '" + wheel.name +
                   "': collision: a drive wheel needs a cylinder or sphere collider");
}

const urdf::Joint& drive_joint(const std::filesystem::path& file, const ElementLines& lines,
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

}  // namespace

RobotModel load_robot_model(const std::filesystem::path& urdf_file,
                            const DriveJointNames& drive_joints) {
  return parse_robot_model(read_text_file(urdf_file), urdf_file, drive_joints);
}

RobotModel parse_robot_model(const std::string& xml, const std::filesystem::path& urdf_file,
                             const DriveJointNames& drive_joints) {
  if (const auto bad = first_invalid_utf8(xml)) {
    throw InputError(urdf_file.string() + ":" + line_and_column(xml, *bad) +
                     ": not valid UTF-8 text");
  }
  tinyxml2::XMLDocument document;
  check_xml(urdf_file, xml, document);
  check_joint_tree(urdf_file, document);
  const ElementLines lines(urdf_file, document);

  CapturingOutputHandler capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!parsed) {
    const std::string why =
        capture.first_error().empty() ? "not a valid URDF" : capture.first_error();
    throw InputError(urdf_file.string() + ": invalid URDF: " + why);
  }

  for (const auto& [name, link] : parsed->links_) check_inertial(lines, *link);

  const urdf::Joint& left = drive_joint(urdf_file, lines, *parsed, drive_joints.left, "left");
  const urdf::Joint& right = drive_joint(urdf_file, lines, *parsed, drive_joints.right, "right");
  const urdf::Link& left_wheel = *parsed->getLink(left.child_link_name);
  const urdf::Link& right_wheel = *parsed->getLink(right.child_link_name);

  RobotModel model;
  model.name = parsed->getName();
  model.source = urdf_file;
  model.drive_joints = drive_joints;

  const double left_radius = wheel_radius_of(lines, left_wheel);
  const double right_radius = wheel_radius_of(lines, right_wheel);
  if (!(left_radius > 0.0) || !std::isfinite(left_radius) ||
      std::abs(left_radius - right_radius) > 1e-9 * left_radius) {
    throw InputError(urdf_file.string() + ": drive wheels must share one positive radius (got " +
                     readable_text(left_radius) + " and " + readable_text(right_radius) + ")");
  }
  model.wheel_radius = left_radius;

  const Eigen::Isometry3d left_pose = link_in_root(left_wheel);
  const Eigen::Isometry3d right_pose = link_in_root(right_wheel);
  const Eigen::Vector3d axle = left_pose.translation() - right_pose.translation();
  model.track_width = axle.norm();
  if (!(model.track_width > 0.0) || !std::isfinite(model.track_width)) {
    throw InputError(urdf_file.string() +
                     ": drive-wheel joints must be a finite, non-zero distance apart (got " +
                     readable_text(model.track_width) + " m)");
  }
  const auto check_axis = [&](const urdf::Joint& joint, const Eigen::Isometry3d& pose) {
    const Eigen::Vector3d axis =
        pose.linear() * Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    if (std::abs(axis.normalized().dot(axle.normalized())) < 1.0 - 1e-6) {
      throw InputError(lines.at("joint", joint.name) + "joint '" + joint.name +
                       "': axis: must be parallel to the axle between the two drive wheels");
    }
  };
  check_axis(left, left_pose);
  check_axis(right, right_pose);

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
