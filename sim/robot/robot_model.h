#pragma once

#include <urdf_model/model.h>

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/robot/mesh_file.h"

namespace wmr {

/// The driven wheel joints of each side. Differential drive names one joint a side;
/// skid steer names every driven joint of a side, and each gets the side's set-point.
struct DriveJointNames {
  std::vector<std::string> left{"left_wheel_joint"};
  std::vector<std::string> right{"right_wheel_joint"};
};

/// How a URDF is read.
struct RobotLoadOptions {
  DriveJointNames drive_joints;
  std::vector<std::filesystem::path> package_paths;  // searched for package:// and
                                                     // $(find) before $ROS_PACKAGE_PATH
  /// Values of a xacro file's <xacro:arg>s (name -> value as text), as `xacro f a:=1`
  /// passes them; an arg not named here takes its default. Each must be one the file
  /// declares or reads (UnknownXacroArgError), and a plain URDF takes none.
  std::map<std::string, std::string> xacro_args{};
};

/// An arg of RobotLoadOptions::xacro_args that the robot file neither declares
/// (<xacro:arg>) nor reads ($(arg NAME)), or any arg for a file that is not xacro. xacro
/// itself ignores such an arg; here it is an error, since a misspelt arg would silently
/// leave its default in place.
class UnknownXacroArgError : public InputError {
 public:
  UnknownXacroArgError(std::string arg, const std::string& text)
      : InputError(text), arg_(std::move(arg)) {}
  /// The arg's name as given.
  const std::string& arg() const { return arg_; }

 private:
  std::string arg_;
};

/// A mesh a link uses, resolved and read at load.
struct RobotMesh {
  std::string link;
  int line{0};                               // of its <mesh> element in the URDF
  std::string uri;                           // as written
  std::filesystem::path file;                // what it resolved to
  bool collision{false};                     // a <collision> (else a <visual>)
  std::shared_ptr<const MeshPoints> points;  // a collision mesh's points, read with assimp
                                             // at load; null for a visual (the renderer
                                             // parses it; at load its bytes are read)
};

/// A link's robot-side friction as Gazebo means it: mu1 along the first friction
/// direction (a wheel's rolling direction, perpendicular to its axle in the contact plane),
/// mu2 across it (along the axle).
struct LinkFriction {
  double mu1{1.0};  // [-], >= 0
  double mu2{1.0};  // [-], >= 0
  bool operator==(const LinkFriction&) const = default;
};

/// A differential-drive or skid-steer robot read from a URDF: the numbers the kinematic
/// model needs, and the parsed model itself for the physics builder and the renderer.
///
/// Geometry comes from the drive joints and the wheels' collision geometry, in the root
/// link's frame (x forward, y left, z up as REP 103 has it):
/// - wheel_radius: of each drive wheel's first collider (cylinder, sphere, or a mesh's
///   farthest point from the joint axis); all drive wheels must share it;
/// - axle_centre: x and y the mean of the two sides' mean joint positions, z the mean
///   joint height less the wheel radius (the ground under the axle): the point whose
///   pose the run tracks;
/// - track_width: lateral (y) distance between the two sides' mean joint positions.
struct RobotModel {
  std::string name;                                // the URDF's robot name
  std::filesystem::path source;                    // the URDF (or xacro) file it came from
  std::vector<std::filesystem::path> xacro_files;  // the files xacro expansion read besides
                                                   // `source` (includes, YAML), read order
  DriveJointNames drive_joints;
  double wheel_radius{0.0};   // [m]
  double track_width{0.0};    // [m]
  double wheel_inertia{0.0};  // [kg m^2], the least of the drive wheels' about their axles
  Eigen::Vector3d axle_centre{Eigen::Vector3d::Zero()};     // [m], in the root link frame
  double total_mass{0.0};                                   // [kg], sum over all links
  Eigen::Vector3d centre_of_mass{Eigen::Vector3d::Zero()};  // [m], in the root link frame
  std::vector<RobotMesh> meshes;                            // every <mesh>, in file order
  // link -> robot-side coefficients from <gazebo reference><mu1>/<mu2>; a link no axle
  // turns has no rolling direction: the smaller both ways
  std::map<std::string, LinkFriction> link_friction;
  std::vector<std::string> fixed_casters;  // links fixed to the root's body whose colliders
                                           // reach within max(3 mm, r / 10) of the ground: ball or
                                           // skid casters drawn as a box, cylinder or sphere
  // each fixed caster's lowest point above the drive wheels' ground [m] (< 0: below)
  std::map<std::string, double> fixed_caster_height;
  std::map<std::string, double> joint_effort_limit;    // drive joint -> <limit effort> [N m]
  std::map<std::string, double> joint_velocity_limit;  // drive joint -> <limit velocity> [rad/s]
  std::shared_ptr<const urdf::ModelInterface> urdf;    // the whole parsed model, without the
                                                       // zero-size geometry `warnings` name
  std::vector<std::string> warnings;  // what the load let pass but a user should know, one
                                      // line each ("FILE:LINE: link 'L': ..."), file order

  /// A <mesh filename> of `link`'s collisions or visuals, as resolved (and for a
  /// collision, read). REQUIRES: it is in `meshes`.
  const RobotMesh& mesh(const std::string& link, const std::string& uri, bool collision) const;
  /// Every drive joint, left side first.
  std::vector<std::string> all_drive_joints() const;
};

/// Parses and validates `urdf_file`, first expanding it when it is xacro (is_xacro:
/// named .xacro, or declaring the xacro namespace; see xacro_expander.h) with
/// `options.xacro_args`. Throws UnknownXacroArgError "FILE: ..." for an arg the file does
/// not declare or read (or any arg for a plain URDF), before any check of the URDF.
/// Throws InputError naming the file, line and link or joint (for
/// an expansion, the xacro file and line the element was written at) for: a missing,
/// unreadable or invalid file; wrong or unsupported xacro; xacro in a plain URDF (leftover
/// `${...}`); a drive joint that is
/// missing, not continuous/revolute, named twice, or on the other side (a left joint whose
/// origin lies right of the axle centre); drive wheels of different radii or axes not
/// along the robot's y axis; a link with invalid inertia; a body (a link and the links
/// fixed to it) without mass; a mesh that cannot be resolved or read.
/// A <visual> or <collision> whose box, cylinder or sphere has a zero size is dropped from
/// `urdf` (it draws and collides nothing) and named in `warnings`; a negative size is an
/// error. Joint <dynamics damping friction> (>= 0) is kept in `urdf` for the simulation.
RobotModel load_robot_model(const std::filesystem::path& urdf_file,
                            const RobotLoadOptions& options);

/// The same from URDF text already read; `urdf_file` names it in messages and anchors
/// relative mesh paths.
RobotModel parse_robot_model(const std::string& xml, const std::filesystem::path& urdf_file,
                             const RobotLoadOptions& options);

}  // namespace wmr
