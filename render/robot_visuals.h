#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "controller/pose.h"
#include "render/texture_image.h"
#include "render/triangle_mesh.h"
#include "sim/robot/robot_model.h"

namespace wmr {

/// The most triangles a robot's visuals draw before their largest meshes are simplified
/// (simplify_mesh). The paper robot draws 3,566; llvmpipe costs about 0.14 us of CPU a
/// triangle more, so a robot at the budget renders a frame in about 1.3x the paper
/// robot's time (tests/bench/README.md, heavy_mesh).
inline constexpr std::size_t kRobotTriangleBudget = 10000;

/// One URDF <visual>, or one material's surface of its mesh: its triangles in the
/// visual's frame, its colour and, for a textured surface, its texture.
struct VisualPart {
  int link{0};                                                      // index into link_poses()
  Eigen::Isometry3d link_to_visual{Eigen::Isometry3d::Identity()};  // the <origin>
  TriangleMesh mesh;                               // textured exactly when `texture` is set
  Eigen::Vector4f colour{0.6f, 0.6f, 0.6f, 1.0f};  // linear RGBA in [0, 1]
  std::shared_ptr<const TextureImage> texture;     // drawn lit, instead of `colour`
  std::filesystem::path texture_file;              // where it came from ("" when embedded)
};

/// The robot as drawn: every <visual> of the URDF (meshes through assimp, boxes,
/// cylinders and spheres tessellated) and the kinematic tree that places them.
///
/// Colour: the <visual>'s URDF material, else the mesh file's own (per material), else
/// grey. A mesh material's diffuse texture is drawn whatever the URDF material says, as
/// RViz keeps a mesh's own materials (load_mesh). Meshes are the files RobotModel
/// resolved at load (package://, file://, relative paths).
/// A <cylinder> on a link that a revolute or continuous joint turns gets a radial
/// marker strip in a contrasting colour, so that its rotation can be seen.
/// A robot whose visuals draw over kRobotTriangleBudget triangles has its largest mesh
/// surfaces simplified at load to share what the budget leaves (triangle_cap), each
/// within kSimplificationError of its surface; a surface that bound stops above its
/// share draws more triangles, with a warning naming the URDF, the link and the mesh.
class RobotVisuals {
 public:
  /// Throws InputError (bad input, exit 2) naming the URDF, its line, the link and the
  /// file when a mesh or its texture cannot be loaded.
  explicit RobotVisuals(const RobotModel& model);

  const std::vector<VisualPart>& parts() const { return parts_; }

  /// World pose of every link when the robot stands on flat ground with its axle centre
  /// (RobotModel::axle_centre) at `pose`, the drive wheels touching it, and the drive joints
  /// are at `wheel_angle_l`, `wheel_angle_r` [rad]; every other joint at 0.
  std::vector<Eigen::Isometry3d> link_poses(const Pose2& pose, double wheel_angle_l,
                                            double wheel_angle_r) const;
  /// The same with the axle centre's ground point at `axle_ground` and the root link turned
  /// by `attitude` (yaw, pitch, roll): the robot on a slope, a bump or an obstacle.
  std::vector<Eigen::Isometry3d> link_poses(const Eigen::Vector3d& axle_ground,
                                            const Eigen::Matrix3d& attitude, double wheel_angle_l,
                                            double wheel_angle_r) const;

  double base_height() const { return base_height_; }  // base_link above the ground [m]

  /// The box around every visual's triangles with the robot at rest: axle centre at the
  /// origin, heading +x, every joint at 0 [m].
  const Eigen::AlignedBox3d& rest_bounds() const { return rest_bounds_; }

 private:
  struct LinkNode {
    int parent{-1};  // index of the parent link, -1 for the root; parents come first
    Eigen::Isometry3d joint_origin{Eigen::Isometry3d::Identity()};
    Eigen::Vector3d axis{Eigen::Vector3d::UnitX()};
    int motion{0};  // 0 fixed, 1 rotation about axis, 2 translation along axis
    int drive{0};   // 0 none, 1 the left drive joint, 2 the right one
  };

  std::vector<LinkNode> links_;
  std::vector<VisualPart> parts_;
  Eigen::Vector3d axle_centre_{Eigen::Vector3d::Zero()};  // in the root link frame [m]
  double base_height_{0.0};
  Eigen::AlignedBox3d rest_bounds_;
};

}  // namespace wmr
