// Tests what load_robot_model makes of URDFs written the way ROS description packages
// publish them (tests/data/robots): the numbers a user reads off the file, and the one-line
// message each common mistake gets.
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>

#include "sim/bullet/anisotropic_friction.h"
#include "sim/bullet/ground_world.h"
#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/io/input_error.h"
#include "sim/io/warning.h"
#include "sim/robot/robot_model.h"
#include "tests/support/warning_capture.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(WMRSIM_SOURCE_DIR) / "tests/data/robots";
const fs::path kWorkspace = kData / "ws";
const fs::path kPackage = kWorkspace / "src/wmr_test_description";
const fs::path kRobotsFolder = fs::path(WMRSIM_SOURCE_DIR) / "robots";

/// 1-based line of the first line of `file` containing `text`, 0 when none: messages name
/// the line of the element at fault, and the test data states where that element is.
int line_of(const fs::path& file, const std::string& text) {
  std::ifstream in(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find(text) != std::string::npos) return number;
  }
  return 0;
}

class RobotModelConventions : public ::testing::Test {
 protected:
  void SetUp() override {
    // No package roots from the machine running the tests: messages list the roots.
    for (const char* name : {"ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"}) {
      if (const char* value = std::getenv(name)) saved_.emplace_back(name, value);
      ::unsetenv(name);
    }
  }
  void TearDown() override {
    for (const auto& [name, value] : saved_) ::setenv(name.c_str(), value.c_str(), 1);
  }

  static fs::path urdf(const std::string& name) { return kPackage / "urdf" / name; }
  static RobotModel load(const std::string& name, const DriveJointNames& joints = {}) {
    return load_robot_model(urdf(name), RobotLoadOptions{joints, {kWorkspace}});
  }
  static std::string error_of(const fs::path& file, const DriveJointNames& joints = {},
                              const std::vector<fs::path>& roots = {kWorkspace}) {
    try {
      load_robot_model(file, RobotLoadOptions{joints, roots});
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  /// "FILE:LINE: " of the first line of `name` holding `text`.
  static std::string at(const std::string& name, const std::string& text) {
    const int line = line_of(urdf(name), text);
    EXPECT_GT(line, 0) << text << " not in " << name;
    return urdf(name).string() + ":" + std::to_string(line) + ": ";
  }

 private:
  std::vector<std::pair<std::string, std::string>> saved_;
};

// footprint_robot.urdf, all in base_footprint's frame (base_link at z = 0.05):
//   base_link  2.0 kg  at (-0.05, 0, 0.08)
//   battery    0.5 kg  at ( 0.04, 0, 0.07)
//   left_rim   0.2 kg  at ( 0.02, 0.164, 0.05)   wheel frame z (the axle) is +y: rpy -pi/2
//   right_rim  0.2 kg  at ( 0.02, -0.136, 0.05)  the same 4 mm along +y
//   caster     0.05 kg at (-0.2, 0, 0.015)
// M = 2.95 kg; COM = sum m p / M = (-0.082, 0.0056, 0.21575) / 2.95.
// 1e-6 m: rpy="-1.5708" is pi/2 to 3.7e-6 rad, which moves the rims by 1.5e-8 m.
TEST_F(RobotModelConventions, MasslessFootprintRootLoadsWithTheMergedMassAndCentreOfMass) {
  const RobotModel model = load("footprint_robot.urdf");
  EXPECT_EQ(model.urdf->getRoot()->name, "base_footprint");
  EXPECT_NEAR(model.total_mass, 2.95, 1e-12);
  EXPECT_NEAR(model.centre_of_mass.x(), -0.082 / 2.95, 1e-6);
  EXPECT_NEAR(model.centre_of_mass.y(), 0.0056 / 2.95, 1e-6);
  EXPECT_NEAR(model.centre_of_mass.z(), 0.21575 / 2.95, 1e-6);
}

TEST_F(RobotModelConventions, MasslessFootprintAndMasslessWheelLinksBuildInBullet) {
  // Fixed links merge into the body they hang from: the base carries base_link and the
  // battery (2.5 kg), each wheel its rim (0.2 kg); the caster (0.05 kg) rides on its own
  // sprung mount (sim/bullet/caster_mount.h).
  const RobotModel model = load("footprint_robot.urdf");
  GroundWorld world(PhysicsConfig{});
  const UrdfMultibody built(model, std::nullopt, btTransform::getIdentity(),
                            MultibodyBuildOptions{}, world.world());
  EXPECT_NEAR(built.total_mass(), 2.95, 1e-12);
  EXPECT_NEAR(built.body().getBaseMass(), 2.5, 1e-12);
  for (const char* joint : {"left_wheel_joint", "right_wheel_joint"}) {
    const std::optional<int> link = built.link_of_joint(joint);
    ASSERT_TRUE(link) << joint;
    EXPECT_NEAR(built.body().getLinkMass(*link), 0.2, 1e-12) << joint;
  }
}

TEST_F(RobotModelConventions, WheelInertiaComesFromTheLinkFixedToTheWheel) {
  // The rim's izz = 2.5e-4 kg m^2 about the axle; it sits 4 mm along the axle, which adds
  // no moment about it (an offset |d|^2 would add m d^2 = 3.2e-6).
  const RobotModel model = load("footprint_robot.urdf");
  EXPECT_NEAR(model.wheel_inertia, 2.5e-4, 1e-12);
}

TEST_F(RobotModelConventions, AxleCentreAndTrackWidthComeFromTheDriveJoints) {
  // Joints at (0.02, 0.16, 0.05) and (0.02, -0.14, 0.05) in base_footprint's frame, wheel
  // radius 0.05: track = 0.16 - (-0.14) = 0.30 m; axle centre = their midpoint
  // (0.02, 0.01) on the ground under it, z = 0.05 - 0.05 = 0.
  const RobotModel model = load("footprint_robot.urdf");
  EXPECT_NEAR(model.wheel_radius, 0.05, 1e-12);
  EXPECT_NEAR(model.track_width, 0.30, 1e-12);
  EXPECT_NEAR(model.axle_centre.x(), 0.02, 1e-12);
  EXPECT_NEAR(model.axle_centre.y(), 0.01, 1e-12);
  EXPECT_NEAR(model.axle_centre.z(), 0.0, 1e-12);
  EXPECT_EQ(model.joint_effort_limit.at("left_wheel_joint"), 1.5);
  EXPECT_EQ(model.joint_velocity_limit.at("right_wheel_joint"), 12.0);
}

TEST_F(RobotModelConventions, BallCasterOnAFixedJointIsAFixedCaster) {
  // The caster ball's bottom: 0.05 - 0.035 - 0.015 = 0, the ground under the axle. The
  // chassis box's bottom is 0.05 m up, over max(3 mm, r / 10) = 5 mm: not a caster.
  EXPECT_EQ(load("footprint_robot.urdf").fixed_casters, std::vector<std::string>{"caster_link"});
  // The mesh robot's wedge reaches 0.01 m above the ground, over r / 10 = 4 mm.
  EXPECT_TRUE(load("mesh_robot.urdf").fixed_casters.empty());
}

TEST_F(RobotModelConventions, WheelRadiusOfAMeshWheelIsItsFarthestPointFromTheAxle) {
  // wheel_octagon.stl: an octagon of circumradius 40 mm, turned 22.5 deg, 60 mm wide,
  // scaled by 0.001. Its farthest point from the axle is a corner, 0.04 m; its bounding
  // box would say 0.04 cos(22.5 deg) = 0.03696 m and its farthest point from the centre
  // hypot(0.04, 0.03) = 0.05 m. 1e-6 m: the ASCII file holds 4 decimals of a millimetre.
  const RobotModel model = load("mesh_robot.urdf");
  EXPECT_NEAR(model.wheel_radius, 0.04, 1e-6);
  EXPECT_NEAR(model.track_width, 0.2, 1e-12);
  EXPECT_NEAR(model.axle_centre.z(), -0.04, 1e-6);
}

TEST_F(RobotModelConventions, PackageMeshesAreResolvedAndReadInBinaryAndAsciiStl) {
  const RobotModel model = load("mesh_robot.urdf");
  const std::string box_binary = "package://wmr_test_description/meshes/box_binary.stl";
  const std::string wedge = "package://wmr_test_description/meshes/chassis_wedge.stl";
  const std::string wheel = "package://wmr_test_description/meshes/wheel_octagon.stl";
  const std::string box_ascii = "package://wmr_test_description/meshes/box_ascii.stl";
  struct Expected {
    std::string link, uri;
    bool collision;
  };
  // File order; a link's visuals before its collisions.
  const std::vector<Expected> expected = {
      {"base_link", box_binary, false}, {"base_link", wedge, true},    {"left_wheel", wheel, false},
      {"left_wheel", wheel, true},      {"right_wheel", wheel, false}, {"right_wheel", wheel, true},
      {"sensor_link", box_ascii, false}};
  ASSERT_EQ(model.meshes.size(), expected.size());
  int previous_line = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const RobotMesh& mesh = model.meshes[i];
    EXPECT_EQ(mesh.link, expected[i].link) << i;
    EXPECT_EQ(mesh.uri, expected[i].uri) << i;
    EXPECT_EQ(mesh.collision, expected[i].collision) << i;
    const std::string file = expected[i].uri.substr(expected[i].uri.rfind('/') + 1);
    EXPECT_EQ(mesh.file, kPackage / "meshes" / file) << i;
    EXPECT_GT(mesh.line, previous_line) << i;
    previous_line = mesh.line;
    // Collision meshes are read into points at load; visuals are only checked readable.
    EXPECT_EQ(mesh.points != nullptr, expected[i].collision) << i;
  }
  EXPECT_EQ(model.meshes[0].line,
            line_of(urdf("mesh_robot.urdf"), "<mesh filename=\"" + box_binary));
  // One file read once, shared by every link that uses it.
  EXPECT_EQ(model.meshes[3].points, model.meshes[5].points);
  // box_binary.stl and box_ascii.stl hold the same 200 x 120 x 60 mm box, 12 triangles.
  for (const std::string& uri : {box_binary, box_ascii}) {
    const RobotMesh& mesh = model.mesh(uri == box_binary ? "base_link" : "sensor_link", uri, false);
    const std::shared_ptr<const MeshPoints> points = read_mesh_points(mesh.file);
    EXPECT_EQ(points->triangles, 12) << uri;
    Eigen::Vector3d low = points->points.front(), high = low;
    for (const Eigen::Vector3d& p : points->points) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    EXPECT_NEAR((high - low - Eigen::Vector3d(200, 120, 60)).norm(), 0.0, 1e-4) << uri;
  }
}

TEST_F(RobotModelConventions, PackageMeshesResolveThroughRosPackagePathWithoutPackagePaths) {
  ::setenv("ROS_PACKAGE_PATH", kWorkspace.string().c_str(), 1);
  const RobotModel model = load_robot_model(urdf("mesh_robot.urdf"), RobotLoadOptions{});
  EXPECT_EQ(model.meshes.front().file, kPackage / "meshes/box_binary.stl");
}

TEST_F(RobotModelConventions, PackageMeshesOfTheUrdfsOwnPackageResolveWithNoSetting) {
  // mesh_robot.urdf lies in wmr_test_description (its package.xml one folder up): neither
  // package_paths nor ROS_PACKAGE_PATH is needed for its own package:// meshes.
  const RobotModel model = load_robot_model(urdf("mesh_robot.urdf"), RobotLoadOptions{});
  ASSERT_EQ(model.meshes.size(), 7u);
  for (const RobotMesh& mesh : model.meshes) {
    EXPECT_EQ(mesh.file.parent_path(), fs::canonical(kPackage / "meshes")) << mesh.uri;
  }
  // Read as through a root: the same wheel radius (the octagon's farthest point).
  EXPECT_EQ(model.wheel_radius, load("mesh_robot.urdf").wheel_radius);
}

TEST_F(RobotModelConventions, ZeroSizeGeometryIsSkippedWithAWarningNamingFileLinkAndLine) {
  // RViz and Gazebo accept such placeholders; they draw and collide nothing.
  const std::string name = "zero_size_geometry.urdf";
  const RobotModel model = load(name);
  const std::string skipped = ": zero size, skipped (it draws and collides nothing)";
  EXPECT_EQ(model.warnings,
            (std::vector<std::string>{
                at(name, "<box size=\"0 0 0\"/>") +
                    "link 'base_footprint': <visual> <box size=\"0 0 0\">" + skipped,
                at(name, "<cylinder radius=\"0\" length=\"0\"/>") +
                    "link 'laser_link': <visual> <cylinder radius=\"0\" length=\"0\">" + skipped,
                at(name, "<sphere radius=\"0\"/>") +
                    "link 'imu_link': <collision> <sphere radius=\"0\">" + skipped}));
  // Gone from the parsed model that the renderer and the collider builder read; the
  // laser's second, real visual stays.
  EXPECT_TRUE(model.urdf->getLink("base_footprint")->visual_array.empty());
  EXPECT_EQ(model.urdf->getLink("base_footprint")->visual, nullptr);
  const auto& laser = model.urdf->getLink("laser_link")->visual_array;
  ASSERT_EQ(laser.size(), 1u);
  EXPECT_EQ(static_cast<const urdf::Cylinder&>(*laser.front()->geometry).radius, 0.03);
  EXPECT_TRUE(model.urdf->getLink("imu_link")->collision_array.empty());

  // The base's first friction group (mu 1: base_link and imu_link) holds the chassis box
  // alone; the caster (mu 0, a fixed caster) is the second group.
  GroundWorld world(PhysicsConfig{});
  const UrdfMultibody built(model, std::nullopt, btTransform::getIdentity(),
                            MultibodyBuildOptions{}, world.world());
  const auto* compound =
      static_cast<const btCompoundShape*>(built.body().getBaseCollider()->getCollisionShape());
  ASSERT_EQ(compound->getNumChildShapes(), 1);
  EXPECT_EQ(compound->getChildShape(0)->getShapeType(), BOX_SHAPE_PROXYTYPE);
  EXPECT_NEAR(built.total_mass(), 2.46, 1e-12);  // the IMU's mass stays: 2 + 0.01 + 0.4 + 0.05
}

TEST_F(RobotModelConventions, ANegativeOrNonFiniteSizeIsStillBadInput) {
  const fs::path folder = fs::path(::testing::TempDir()) / "zero_size";
  fs::create_directories(folder);
  std::ifstream in(urdf("zero_size_geometry.urdf"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    const fs::path file = folder / "robot.urdf";
    std::ofstream(file) << changed;
    return file;
  };
  const int line = line_of(urdf("zero_size_geometry.urdf"), "<sphere radius=\"0\"/>");
  const fs::path negative = with("<sphere radius=\"0\"/>", "<sphere radius=\"-0.01\"/>");
  EXPECT_EQ(error_of(negative), negative.string() + ":" + std::to_string(line) +
                                    ": <sphere radius>: must be >= 0 (got '-0.01')");
  const fs::path infinite = with("<sphere radius=\"0\"/>", "<sphere radius=\"inf\"/>");
  EXPECT_EQ(error_of(infinite), infinite.string() + ":" + std::to_string(line) +
                                    ": <sphere radius>: expected finite numbers (got 'inf')");
}

TEST_F(RobotModelConventions, AGeometryUrdfdomWouldDropIsRefusedNamingTheLine) {
  // urdfdom drops a <visual> or <collision> it cannot read with only a console message;
  // each form is refused at its element's line instead of loading a robot without it.
  const fs::path folder = fs::path(::testing::TempDir()) / "dropped_geometry";
  fs::create_directories(folder);
  const fs::path original = urdf("zero_size_geometry.urdf");
  std::ifstream in(original);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string sphere = "<sphere radius=\"0\"/>";
  const std::string at = ":" + std::to_string(line_of(original, sphere)) + ": ";
  const std::string imu = "link 'imu_link': <collision>: ";
  const std::map<std::string, std::string> refusals = {
      {"<sphere/>", imu + "<sphere>: missing radius (a sphere needs a radius)"},
      {"<box/>", imu + "<box>: missing size (a box needs a size)"},
      {"<cylinder radius=\"0.02\" lenght=\"0.1\"/>",
       imu + "<cylinder radius=\"0.02\" lenght=\"0.1\">: missing length (a cylinder needs "
             "both radius and length)"},
      {"<mesh filename=\"\"/>",
       imu + "<mesh filename=\"\">: missing filename (a mesh needs a filename)"},
      {"<capsule radius=\"0.02\" length=\"0.1\"/>",
       imu + "<capsule radius=\"0.02\" length=\"0.1\">: not a URDF geometry (expected box, "
             "cylinder, sphere or mesh)"},
      {"", imu + "empty <geometry> (expected box, cylinder, sphere or mesh)"},
  };
  for (const auto& [shape, message] : refusals) {
    std::string changed = text;
    changed.replace(changed.find(sphere), sphere.size(), shape);
    const fs::path file = folder / "robot.urdf";
    std::ofstream(file) << changed;
    EXPECT_EQ(error_of(file), file.string() + at + message) << shape;
  }
  // A material without a name: urdfdom's own reason, at the link.
  std::string unnamed = text;
  const std::string laser_visual = "<cylinder radius=\"0.03\"";
  ASSERT_NE(unnamed.find(laser_visual), std::string::npos);
  const std::size_t geometry_end = unnamed.find("</geometry>", unnamed.find(laser_visual));
  unnamed.insert(geometry_end + std::string("</geometry>").size(),
                 "<material><color rgba=\"1 0 0 1\"/></material>");
  const fs::path file = folder / "robot.urdf";
  std::ofstream(file) << unnamed;
  EXPECT_EQ(error_of(file), file.string() + ":" +
                                std::to_string(line_of(original, "<link name=\"laser_link\"")) +
                                ": link 'laser_link': a <visual> urdfdom could not read: Visual "
                                "material must contain a name attribute");
}

TEST_F(RobotModelConventions, SkidSteerHasFourDriveWheelsAndTheTrackOfTheSidesMeans) {
  // Left joints (0.2, 0.2) and (-0.1, 0.22), right (0.2, -0.21) and (-0.1, -0.21), 0.02 m
  // below base_link, r = 0.08: side means (0.05, 0.21) and (0.05, -0.21), so track 0.42 m
  // (the front joints alone would give 0.41) and axle centre (0.05, 0, -0.02 - 0.08).
  const DriveJointNames joints{{"front_left_wheel_joint", "rear_left_wheel_joint"},
                               {"front_right_wheel_joint", "rear_right_wheel_joint"}};
  const RobotModel model = load("skid_steer_4wd.urdf", joints);
  EXPECT_EQ(model.all_drive_joints().size(), 4u);
  EXPECT_NEAR(model.track_width, 0.42, 1e-12);
  EXPECT_NEAR(model.axle_centre.x(), 0.05, 1e-12);
  EXPECT_NEAR(model.axle_centre.y(), 0.0, 1e-12);
  EXPECT_NEAR(model.axle_centre.z(), -0.1, 1e-12);
  EXPECT_NEAR(model.wheel_radius, 0.08, 1e-12);
  EXPECT_NEAR(model.wheel_inertia, 0.003, 1e-12);  // the least: the rear wheels'
  EXPECT_NEAR(model.total_mass, 13.5, 1e-12);

  GroundWorld world(PhysicsConfig{});
  const UrdfMultibody built(model, std::nullopt, btTransform::getIdentity(),
                            MultibodyBuildOptions{}, world.world());
  ASSERT_EQ(built.drive_wheels().size(), 4u);
  EXPECT_EQ(std::count_if(built.drive_wheels().begin(), built.drive_wheels().end(),
                          [](const DriveWheelLink& wheel) { return wheel.left; }),
            2);
}

TEST_F(RobotModelConventions, SwappedDriveJointsAreRefusedNamingTheJointAndTheSwap) {
  // swapped_joints.urdf: left_wheel_joint at y = -0.15, right_wheel_joint at +0.15; the
  // axle centre is at y = 0, so the left joint is 0.15 m to the right.
  EXPECT_EQ(error_of(urdf("swapped_joints.urdf")),
            at("swapped_joints.urdf", "joint name=\"left_wheel_joint\"") +
                "joint 'left_wheel_joint' is listed in drive_joints.left but its origin is on "
                "the robot's right (y = -0.15 m from the axle centre; +y is left): swap "
                "drive_joints.left and .right");
  // A correct URDF with the names given the wrong way round: right_wheel_joint (y = -0.14)
  // is 0.15 m right of the axle centre (y = 0.01).
  EXPECT_EQ(error_of(urdf("footprint_robot.urdf"), {{"right_wheel_joint"}, {"left_wheel_joint"}}),
            at("footprint_robot.urdf", "joint name=\"right_wheel_joint\"") +
                "joint 'right_wheel_joint' is listed in drive_joints.left but its origin is on "
                "the robot's right (y = -0.15 m from the axle centre; +y is left): swap "
                "drive_joints.left and .right");
}

TEST_F(RobotModelConventions, XacroInAPlainUrdfIsRefusedNamingTheLine) {
  // xacro_name.urdf neither is named .xacro nor declares the xacro namespace: it is not
  // expanded, and its ${prefix} is refused.
  const std::string hint =
      ": xacro in a plain URDF; name the file .xacro or declare "
      "xmlns:xacro=\"http://www.ros.org/wiki/xacro\" on <robot> to have it expanded";
  EXPECT_EQ(error_of(urdf("xacro_name.urdf")),
            at("xacro_name.urdf", "<link name=\"${prefix}base_link\">") +
                "<link name=\"${prefix}base_link\">" + hint);
}

TEST_F(RobotModelConventions, AUrdfThatDeclaresXacroIsExpanded) {
  // xacro_property.urdf declares xmlns:xacro and holds a <xacro:property>: expanded at load.
  const RobotModel model = load("xacro_property.urdf");
  EXPECT_NEAR(model.wheel_radius, 0.05, 1e-12);
}

TEST_F(RobotModelConventions, AMissingMeshFileNamesTheLineTheLinkAndTheFile) {
  EXPECT_EQ(error_of(urdf("missing_mesh.urdf")),
            at("missing_mesh.urdf", "chassis_v2.stl") +
                "link 'base_link': mesh 'package://wmr_test_description/meshes/chassis_v2.stl': "
                "no such file: " +
                (kPackage / "meshes/chassis_v2.stl").string());
}

TEST_F(RobotModelConventions, AnUnknownPackageIsNamedWithTheRootsSearched) {
  const std::string where = at("unknown_package.urdf", "wmr_absent_description") +
                            "link 'base_link': mesh "
                            "'package://wmr_absent_description/meshes/chassis.dae': ";
  EXPECT_EQ(error_of(urdf("unknown_package.urdf")),
            where + "no package 'wmr_absent_description' under the package roots (" +
                kWorkspace.string() + ")");
  EXPECT_EQ(error_of(urdf("unknown_package.urdf"), {}, {}),
            where +
                "no package 'wmr_absent_description' under the package roots (none: set "
                "ROS_PACKAGE_PATH or package_paths)");
}

using wmr::testing::WarningCapture;

TEST_F(RobotModelConventions, GazeboMuLiesAlongTheRollingDirectionAndMu2AlongTheAxle) {
  // left_wheel: mu1 1.2, mu2 0.9, kept both; right_wheel: mu1 0.7 alone -> 0.7 both ways;
  // base_link: value="0.3" and value="0.25", but no axle turns it to say which way mu1 lies
  // -> 0.25 both ways, with a warning. The <gazebo> plugin block has no reference.
  WarningCapture warnings;
  const RobotModel model = load("gazebo_friction.urdf");
  const std::map<std::string, LinkFriction> expected{
      {"base_link", {0.25, 0.25}}, {"left_wheel", {1.2, 0.9}}, {"right_wheel", {0.7, 0.7}}};
  EXPECT_EQ(model.link_friction, expected);
  EXPECT_EQ(warnings.lines,
            std::vector<std::string>{at("gazebo_friction.urdf", "<link name=\"base_link\">") +
                                     "link 'base_link': <gazebo> mu1 0.3, mu2 0.25: no axle turns "
                                     "it to orient mu1 along (its rolling direction), so 0.25 "
                                     "both ways"});

  // The builder gives the right wheel's collider its coefficient, and the left wheel's the
  // larger with the ellipse's scales mu1 / 1.2 = 1 and mu2 / 1.2 = 0.75 about its axle.
  GroundWorld world(PhysicsConfig{});
  const UrdfMultibody built(model, std::nullopt, btTransform::getIdentity(),
                            MultibodyBuildOptions{}, world.world());
  const auto collider_of = [&](const char* joint) {
    const std::optional<int> link = built.link_of_joint(joint);
    EXPECT_TRUE(link) << joint;
    return built.body().getLink(*link).m_collider;
  };
  const btMultiBodyLinkCollider* right = collider_of("right_wheel_joint");
  EXPECT_DOUBLE_EQ(right->getFriction(), 0.7);
  EXPECT_EQ(right->getUserPointer(), nullptr);  // isotropic: solved on the disk, as before
  const btMultiBodyLinkCollider* left = collider_of("left_wheel_joint");
  EXPECT_DOUBLE_EQ(left->getFriction(), 1.2);
  const auto* ellipse = static_cast<const AnisotropicFriction*>(left->getUserPointer());
  ASSERT_NE(ellipse, nullptr);
  EXPECT_DOUBLE_EQ(ellipse->first_scale, 1.0);
  EXPECT_DOUBLE_EQ(ellipse->second_scale, 0.75);
  // The axle in the world: the joint's axis, +y.
  const btVector3 axle = left->getWorldTransform().getBasis() * ellipse->axle;
  EXPECT_NEAR(axle.y(), 1.0, 1e-9);
}

TEST_F(RobotModelConventions, SdfFrictionGivesMuAndMu2AndAGriplessDriveWheelIsWarnedAbout) {
  // <collision><surface><friction><ode><mu>1</mu><mu2>0</mu2>: the left wheel has no grip
  // along its axle (before, the smaller of the two made it 0 both ways, silently).
  WarningCapture warnings;
  const RobotModel model = load("sdf_friction.urdf");
  const std::map<std::string, LinkFriction> expected{{"left_wheel", {1.0, 0.0}},
                                                     {"right_wheel", {0.8, 0.5}}};
  EXPECT_EQ(model.link_friction, expected);
  EXPECT_EQ(warnings.lines,
            std::vector<std::string>{at("sdf_friction.urdf", "<link name=\"left_wheel\">") +
                                     "link 'left_wheel': <gazebo> mu1 1, mu2 0: a drive wheel "
                                     "with mu2 0 has no grip along its axle and slides sideways "
                                     "freely"});
}

TEST_F(RobotModelConventions, AGazeboMuThatIsNotANumberIsRefused) {
  EXPECT_EQ(error_of(urdf("bad_mu.urdf")),
            at("bad_mu.urdf", "<mu1>sticky</mu1>") +
                "<gazebo reference=\"left_wheel\">: <mu1>: must be a number >= 0 (got 'sticky')");
}

TEST_F(RobotModelConventions, TheMiniDiffDriveExampleReadsAsItsHeaderSays) {
  // robots/mini_diff_drive: 0.9 + 2 x 0.037 + 0.01 = 0.984 kg on a massless
  // base_footprint; wheels r = 0.033 at y = +-0.08 on base_link 0.033 m up; wheel izz =
  // 2.015e-5 kg m^2 about the axle; the caster ball is a fixed caster.
  const RobotModel model = load_robot_model(
      kRobotsFolder / "mini_diff_drive/urdf/mini_diff_drive.urdf",
      RobotLoadOptions{{{"wheel_left_joint"}, {"wheel_right_joint"}}, {kRobotsFolder}});
  EXPECT_NEAR(model.total_mass, 0.984, 1e-12);
  EXPECT_NEAR(model.wheel_radius, 0.033, 1e-12);
  EXPECT_NEAR(model.track_width, 0.16, 1e-12);
  EXPECT_NEAR(model.axle_centre.norm(), 0.0, 1e-12);
  EXPECT_NEAR(model.wheel_inertia, 2.015e-5, 1e-12);
  EXPECT_EQ(model.fixed_casters, std::vector<std::string>{"caster_link"});
  for (const RobotMesh& mesh : model.meshes) {
    EXPECT_EQ(mesh.file.parent_path(), kRobotsFolder / "mini_diff_drive/meshes") << mesh.uri;
  }
}

}  // namespace
}  // namespace wmr
