// Tests URDF loading into RobotModel: the paper's numbers come out, broken robots
// are refused with a message naming the file and the element.
#include "sim/robot/robot_model.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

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

// A robot whose base link draws (`part` visual) or collides with (collision) `mesh`
// (a <mesh filename>), on line 3.
std::string robot_with_mesh(const std::string& mesh, const std::string& part = "visual") {
  return "<robot name=\"r\">\n"
         "  <link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" "
         "izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"
         "    <" +
         part + "><geometry><mesh filename=\"" + mesh + "\"/></geometry></" + part +
         ">\n  </link>\n</robot>\n";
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

// Links l0 ... l`joints`, each fixed to the one before: one line per element.
std::string chain(int joints) {
  std::string xml;
  for (int i = 0; i <= joints; ++i) xml += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  for (int i = 1; i <= joints; ++i) {
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" +
           std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) + "\"/></joint>\n";
  }
  return xml;
}

TEST_F(BadRobot, AChainOverTheLinkLimitIsRefusedBeforeAnyWalk) {
  // 20,000 links fixed in a chain once took a minute in a quadratic cycle check and then
  // overflowed the stack of a recursive walk.
  const auto path = write("chain.urdf", "<robot name=\"chain\">\n" + chain(20000) + "</robot>\n");
  EXPECT_EQ(error_of(path), path.string() +
                                ":1: <robot>: 20001 links and 20000 joints, more than 1000 (a "
                                "wheeled robot has a few dozen)");
}

TEST_F(BadRobot, ACycleBehindAChainIsFound) {
  // l0 -> l1 -> ... -> l500, and a -> b -> c -> a off to the side: the linear walk
  // still meets the cycle and names a link on it.
  std::string xml = "<robot name=\"r\">\n" + chain(500);
  xml += "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n";
  for (const auto& [parent, child] : {std::pair{"a", "b"}, {"b", "c"}, {"c", "a"}}) {
    xml += std::string("<joint name=\"") + parent + child + "\" type=\"fixed\"><parent link=\"" +
           parent + "\"/><child link=\"" + child + "\"/></joint>\n";
  }
  const auto path = write("side_cycle.urdf", xml + "</robot>\n");
  EXPECT_EQ(error_of(path), path.string() + ": joints form a cycle through link 'a'");
}

TEST_F(BadRobot, AMeshMustHaveAMeshExtension) {
  // /etc/passwd "loaded" as a mesh once; any file a URDF named was read.
  const auto path = write("passwd_mesh.urdf", robot_with_mesh("/etc/passwd"));
  EXPECT_EQ(error_of(path), path.string() +
                                ":3: link 'base': mesh '/etc/passwd': not a mesh file (expected "
                                ".stl, .dae, .obj or .ply): /etc/passwd");
}

TEST_F(BadRobot, AMeshOutsideTheRobotsFolderAndPackageRootsIsRefused) {
  std::string pattern =
      (std::filesystem::path(::testing::TempDir()) / "outside_robot_XXXXXX").string();
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const std::filesystem::path outside = std::filesystem::path(pattern) / "secret.stl";
  std::ofstream(outside) << "solid x\nendsolid x\n";
  for (const std::string& uri :
       {"file://" + outside.string(), outside.string(),
        "../" + std::filesystem::path(pattern).filename().string() + "/secret.stl"}) {
    const auto path = write("outside_mesh.urdf", robot_with_mesh(uri));
    const std::string message = error_of(path);
    EXPECT_EQ(message.rfind(path.string() + ":3: link 'base': mesh '" + uri +
                                "': outside the robot's folder, its package and the package "
                                "roots: ",
                            0),
              0u)
        << message;
  }
  // A symbolic link inside the robot's folder that points out is refused the same way.
  const auto link = std::filesystem::path(::testing::TempDir()) / "bad_robots" / "link.stl";
  std::filesystem::remove(link);
  std::filesystem::create_symlink(outside, link);
  const auto path = write("linked_mesh.urdf", robot_with_mesh("link.stl"));
  EXPECT_NE(error_of(path).find("': outside the robot's folder"), std::string::npos)
      << error_of(path);
  std::filesystem::remove(link);
  std::filesystem::remove_all(pattern);
}

TEST_F(BadRobot, AnImportersMessageNeverQuotesTheFile) {
  // assimp's errors quote a file's first bytes ("Signature string is: root:$6$...").
  write("secret.stl", "root:$6$a-password-hash:19000:0:99999:7:::\n");
  const auto path = write("secret_mesh.urdf", robot_with_mesh("secret.stl", "collision"));
  const std::string message = error_of(path);
  EXPECT_EQ(message.find("root:"), std::string::npos) << message;
  EXPECT_EQ(message.find("password"), std::string::npos) << message;
  EXPECT_NE(message.find(":3: link 'base': mesh 'secret.stl': cannot read "), std::string::npos)
      << message;
}

TEST_F(BadRobot, ImpossibleGeometryIsRefusedAtItsLine) {
  // urdfdom took "abc" as 0 (then "mass must be > 0 (got 0)"), NaN and negative sizes
  // as they were, and the robot loaded and ran ok.
  const auto replaced = [&](const std::string& name, const std::string& from,
                            const std::string& to) {
    std::string text = robot(good_, good_);
    text.replace(text.find(from), from.size(), to);
    return write(name, text);
  };
  const auto negative = replaced("negative_radius.urdf", "radius=\"0.1\"", "radius=\"-0.1\"");
  EXPECT_EQ(error_of(negative),
            negative.string() + ":2: <cylinder radius>: must be >= 0 (got '-0.1')");
  const auto nan = replaced("nan_length.urdf", "length=\"0.02\"", "length=\"nan\"");
  EXPECT_EQ(error_of(nan),
            nan.string() + ":2: <cylinder length>: expected finite numbers (got 'nan')");
  const auto mass = replaced("text_mass.urdf", "<mass value=\"1\"/>", "<mass value=\"abc\"/>");
  EXPECT_EQ(error_of(mass), mass.string() + ":2: <mass value>: expected a number (got 'abc')");
  const auto origin = replaced("short_origin.urdf", "xyz=\"0 0.2 0\"", "xyz=\"0 0.2\"");
  EXPECT_EQ(error_of(origin),
            origin.string() + ":5: <origin xyz>: expected 3 numbers (got '0 0.2')");
  const auto scale = write("nan_scale.urdf", robot_with_mesh("m.stl\" scale=\"nan 1 1"));
  EXPECT_EQ(error_of(scale),
            scale.string() + ":3: <mesh scale>: expected finite numbers (got 'nan 1 1')");
}

TEST_F(BadRobot, ADriveWheelMustHangFromTheChassis) {
  std::string text = robot(good_, good_);
  const std::string right = "<parent link=\"base\"/><child link=\"rw\"/>";
  text.replace(text.find(right), right.size(), "<parent link=\"lw\"/><child link=\"rw\"/>");
  const auto path = write("wheel_on_wheel.urdf", text);
  EXPECT_EQ(error_of(path), path.string() +
                                ":6: joint 'right_wheel_joint': a drive wheel must hang from the "
                                "chassis (its parent link 'lw' is moved by joint "
                                "'left_wheel_joint')");
}

TEST_F(BadRobot, JointTagsTheSimulationIgnoresAreRefused) {
  const auto with_left_joint = [&](const std::string& name, const std::string& type,
                                   const std::string& inside) {
    std::string text = robot(good_, good_);
    const std::string joint = "<joint name=\"left_wheel_joint\" type=\"continuous\">";
    text.replace(text.find(joint), joint.size(),
                 "<joint name=\"left_wheel_joint\" type=\"" + type + "\">" + inside);
    return write(name, text);
  };
  const auto limits = with_left_joint(
      "limits.urdf", "revolute", "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>");
  EXPECT_EQ(error_of(limits),
            limits.string() +
                ":5: joint 'left_wheel_joint': <limit lower upper> is not "
                "simulated (got -1 to 1); declare the joint continuous, or fixed");
  const auto mimic =
      with_left_joint("mimic.urdf", "continuous", "<mimic joint=\"right_wheel_joint\"/>");
  EXPECT_EQ(error_of(mimic), mimic.string() +
                                 ":5: joint 'left_wheel_joint': <mimic> is not simulated (each "
                                 "moving joint turns freely or is driven)");
  // <dynamics> is simulated (JointDynamics); a negative coefficient is bad input.
  const auto dynamics = with_left_joint("dynamics.urdf", "continuous",
                                        "<dynamics damping=\"0.1\" friction=\"0.02\"/>");
  EXPECT_NO_THROW(load_robot_model(dynamics, {}));
  const auto negative =
      with_left_joint("negative_dynamics.urdf", "continuous", "<dynamics friction=\"-0.02\"/>");
  EXPECT_EQ(error_of(negative),
            negative.string() + ":5: <dynamics friction>: must be >= 0 (got '-0.02')");
}

}  // namespace
}  // namespace wmr
