// Tests URDF loading into RobotModel: the paper's numbers come out, broken robots
// are refused with a message naming the file and the element.
#include "sim/bullet/robot_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/io/input_error.h"
#include "sim/io/text_file.h"

namespace wmr {
namespace {

const std::filesystem::path kPaperRobot =
    std::filesystem::path(WMRSIM_SOURCE_DIR) / "robots/paper_wmr/paper_wmr.urdf";

TEST(RobotModel, PaperRobotHasThePapersNumbers) {
  const RobotModel robot = load_robot_model(kPaperRobot, {});
  EXPECT_EQ(robot.name, "paper_wmr");
  EXPECT_NEAR(robot.wheel_radius, 0.085, 1e-12);  // r, section 3
  EXPECT_NEAR(robot.track_width, 0.504, 1e-12);   // b, section 3
  EXPECT_NEAR(robot.total_mass, 34.0, 1e-9);      // m, section 3
  // d = 0.14 m: the centre of mass ahead of the axle (rounded to 0.1 mm in the URDF).
  EXPECT_NEAR(robot.centre_of_mass.x(), 0.14, 1e-4);
  EXPECT_NEAR(robot.centre_of_mass.y(), 0.0, 1e-12);
}

TEST(RobotModel, YawInertiaAboutTheAxleCentreIsThePapers) {
  // I = 4.89 kg m^2 about the vertical through the axle midpoint: sum over links of
  // izz about the link COM plus m (x^2 + y^2) of the COM (parallel axes).
  const RobotModel robot = load_robot_model(kPaperRobot, {});
  double yaw_inertia = 0.0;
  for (const auto& [name, link] : robot.urdf->links_) {
    Eigen::Vector3d com(link->inertial->origin.position.x, link->inertial->origin.position.y, 0);
    for (const urdf::Link* l = link.get(); l->parent_joint; l = l->getParent().get()) {
      const auto& o = l->parent_joint->parent_to_joint_origin_transform.position;
      com += Eigen::Vector3d(o.x, o.y, 0);  // every joint of this robot is unrotated
    }
    yaw_inertia += link->inertial->izz + link->inertial->mass * com.squaredNorm();
  }
  EXPECT_NEAR(yaw_inertia, 4.89, 1e-3);
}

class BadRobot : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "bad_robots";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path;
  }
  std::string error_of(const std::filesystem::path& path, const DriveJointNames& joints = {}) {
    try {
      load_robot_model(path, RobotLoadOptions{joints, {}});
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  static std::string link(const std::string& name, const std::string& inertial) {
    return "  <link name=\"" + name + "\">" + inertial +
           "<collision><geometry><cylinder radius=\"0.1\" length=\"0.02\"/></geometry>"
           "</collision></link>\n";
  }
  static std::string inertial(const std::string& mass, const std::string& moments) {
    return "<inertial><mass value=\"" + mass + "\"/><inertia " + moments +
           " ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  }
  static std::string wheel_joint(const std::string& name, const std::string& child,
                                 const std::string& y) {
    return "  <joint name=\"" + name +
           "\" type=\"continuous\"><parent link=\"base\"/>"
           "<child link=\"" +
           child + "\"/><origin xyz=\"0 " + y +
           " 0\"/>"
           "<axis xyz=\"0 1 0\"/></joint>\n";
  }
  static std::string robot(const std::string& base_inertial, const std::string& wheel_inertial) {
    return "<robot name=\"r\">\n" + link("base", base_inertial) + link("lw", wheel_inertial) +
           link("rw", wheel_inertial) + wheel_joint("left_wheel_joint", "lw", "0.2") +
           wheel_joint("right_wheel_joint", "rw", "-0.2") + "</robot>\n";
  }
  const std::string good_ = inertial("1", "ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"");
};

TEST_F(BadRobot, AWellFormedMinimalRobotLoads) {
  const RobotModel model = load_robot_model(write("ok.urdf", robot(good_, good_)), {});
  EXPECT_NEAR(model.track_width, 0.4, 1e-12);
  EXPECT_NEAR(model.wheel_radius, 0.1, 1e-12);
}

TEST_F(BadRobot, MissingFile) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "none.urdf";
  EXPECT_EQ(error_of(path), path.string() + ": no such file");
}

TEST_F(BadRobot, NotXml) {
  // tinyxml2 names the line of the element left open.
  const auto path = write("not_xml.urdf", "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  EXPECT_EQ(error_of(path), path.string() + ":2: invalid XML: XML_ERROR_MISMATCHED_ELEMENT");
  const auto other = write("other_root.urdf", "<sdf version=\"1.6\"/>\n");
  EXPECT_EQ(error_of(other), other.string() + ":1: expected a <robot> root element (got <sdf>)");
}

TEST_F(BadRobot, SemanticErrorFromUrdfdom) {
  // Well-formed XML that urdfdom refuses: a joint whose child link does not exist.
  const auto path =
      write("dangling.urdf", "<robot name=\"r\">" + link("base", good_) +
                                 wheel_joint("left_wheel_joint", "ghost", "0.2") + "</robot>\n");
  const std::string message = error_of(path);
  EXPECT_EQ(message.rfind(path.string() + ": invalid URDF: ", 0), 0u) << message;
}

TEST_F(BadRobot, ZeroMass) {
  const auto path =
      write("zero_mass.urdf", robot(good_, inertial("0", "ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"")));
  // urdfdom reads <link> elements in order: lw (line 3) is checked before rw.
  const std::string message = error_of(path);
  EXPECT_TRUE(message == path.string() + ":3: link 'lw': inertial.mass: must be > 0 (got 0)" ||
              message == path.string() + ":4: link 'rw': inertial.mass: must be > 0 (got 0)")
      << message;
}

TEST_F(BadRobot, InertiaBreakingTheTriangleInequality) {
  const auto path =
      write("triangle.urdf", robot(inertial("1", "ixx=\"0.1\" iyy=\"0.1\" izz=\"0.5\""), good_));
  EXPECT_EQ(error_of(path), path.string() +
                                ":2: link 'base': inertial.inertia: not physically valid: "
                                "principal moments must be > 0 and obey I_a + I_b >= I_c (got "
                                "0.1, 0.1, 0.5)");
}

TEST_F(BadRobot, MissingInertialOnAMovingLink) {
  const auto path = write("no_inertial.urdf", robot(good_, ""));
  const std::string message = error_of(path);
  EXPECT_NE(message.find(": link 'lw': inertial: missing (every moving link needs mass and "
                         "inertia, on it or on a link fixed to it)"),
            std::string::npos)
      << message;
}

TEST_F(BadRobot, MissingDriveJoint) {
  const auto path = write("ok2.urdf", robot(good_, good_));
  EXPECT_EQ(error_of(path, {{"left_wheel_joint"}, {"rear_wheel_joint"}}),
            path.string() +
                ": drive_joints.right: no joint named 'rear_wheel_joint' (got joints: "
                "left_wheel_joint, right_wheel_joint)");
}

// A robot whose base link draws `mesh` (a <mesh filename>), on line 3.
std::string robot_with_mesh(const std::string& mesh) {
  return "<robot name=\"r\">\n"
         "  <link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" "
         "izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"
         "    <visual><geometry><mesh filename=\"" +
         mesh + "\"/></geometry></visual>\n  </link>\n</robot>\n";
}

TEST_F(BadRobot, MeshFileOverTheSizeCapIsRefusedBeforeItIsRead) {
  // Sparse: no disk is used, and the loader must not read it.
  const auto huge = std::filesystem::path(::testing::TempDir()) / "bad_robots" / "huge.stl";
  std::filesystem::create_directories(huge.parent_path());
  std::ofstream(huge).close();
  std::filesystem::resize_file(huge, kMaxMeshFileBytes + 1);
  const auto path = write("huge_mesh.urdf", robot_with_mesh("huge.stl"));
  EXPECT_EQ(error_of(path), path.string() +
                                ":3: link 'base': mesh 'huge.stl': larger than 256 MiB: " +
                                huge.string() + " (268435457 bytes)");
  std::filesystem::remove(huge);
}

TEST_F(BadRobot, UrdfOverTheTextSizeCapIsRefusedBeforeItIsRead) {
  const auto path = write("huge.urdf", "");
  std::filesystem::resize_file(path, kMaxTextFileBytes + 1);
  EXPECT_EQ(error_of(path),
            path.string() + ": larger than 256 MiB (268435457 bytes), expected a text file");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wmr
