#pragma once

#include <urdf_model/model.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>

namespace wmr {

/// Names of the two driven wheel joints in a URDF.
struct DriveJointNames {
  std::string left{"left_wheel_joint"};
  std::string right{"right_wheel_joint"};
};

/// A differential-drive robot read from a URDF: the numbers the kinematic model needs,
/// and the parsed model itself for the physics builder.
struct RobotModel {
  std::string name;              // the URDF's robot name
  std::filesystem::path source;  // the URDF file it came from
  DriveJointNames drive_joints;
  double wheel_radius{0.0};  // [m], from the drive wheels' collision cylinder or sphere
  double track_width{0.0};   // [m], distance between the drive-wheel joint origins
  double total_mass{0.0};    // [kg], sum over all links
  Eigen::Vector3d centre_of_mass{Eigen::Vector3d::Zero()};  // [m], in base_link at rest
  std::shared_ptr<const urdf::ModelInterface> urdf;         // the whole parsed model
};

/// Parses and validates `urdf_file`. Throws InputError naming the file (and the link or
/// joint) when the file is missing, unreadable or not valid URDF, when a drive joint is
/// missing or not continuous/revolute, when the two wheels do not share a radius or
/// their axes are not parallel to the axle, or when a link has invalid inertia.
RobotModel load_robot_model(const std::filesystem::path& urdf_file,
                            const DriveJointNames& drive_joints);

/// The same from URDF text already read; `urdf_file` names it in messages.
RobotModel parse_robot_model(const std::string& xml, const std::filesystem::path& urdf_file,
                             const DriveJointNames& drive_joints);

}  // namespace wmr
