// Tests that load_robot_model expands a xacro robot: the test package's diffbot.urdf.xacro
// (main file, included macro files found with $(find), YAML dimensions, args) loads as the
// URDF expanded by hand, its args change the robot, and errors found after expansion name
// the xacro file and line.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/robot/robot_model.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

const fs::path kPackageRoot = fs::path(WMRSIM_SOURCE_DIR) / "tests/data/robots/xacro";
const fs::path kUrdfFolder = kPackageRoot / "wmr_xacro_description/urdf";

RobotLoadOptions options(std::map<std::string, std::string> args = {}) {
  RobotLoadOptions out;
  out.package_paths = {kPackageRoot};
  out.xacro_args = std::move(args);
  return out;
}

std::set<std::string> joint_names(const RobotModel& model) {
  std::set<std::string> out;
  for (const auto& [name, joint] : model.urdf->joints_) out.insert(name);
  return out;
}

TEST(XacroRobot, TheExpandedRobotEqualsTheHandWrittenUrdf) {
  const RobotModel xacro = load_robot_model(kUrdfFolder / "diffbot.urdf.xacro", options());
  const RobotModel urdf = load_robot_model(kUrdfFolder / "diffbot_expanded.urdf", options());
  EXPECT_EQ(xacro.name, "wmr_xacro_diffbot");
  EXPECT_EQ(xacro.name, urdf.name);
  // Chassis 10 kg, two wheels of 0.5 kg, a 0.2 kg caster (dimensions.yaml).
  EXPECT_NEAR(xacro.total_mass, 11.2, 1e-12);
  EXPECT_NEAR(xacro.total_mass, urdf.total_mass, 1e-12);
  EXPECT_NEAR(xacro.wheel_radius, 0.08, 1e-12);
  EXPECT_NEAR(xacro.wheel_radius, urdf.wheel_radius, 1e-12);
  EXPECT_NEAR(xacro.track_width, 0.36, 1e-12);  // wheel_separation
  EXPECT_NEAR(xacro.track_width, urdf.track_width, 1e-12);
  EXPECT_NEAR(xacro.wheel_inertia, urdf.wheel_inertia, 1e-15);  // 0.5 r^2 / 2 = 0.0016
  EXPECT_NEAR((xacro.centre_of_mass - urdf.centre_of_mass).norm(), 0.0, 1e-12);
  EXPECT_EQ(joint_names(xacro),
            (std::set<std::string>{"caster_joint", "left_wheel_joint", "right_wheel_joint"}));
  EXPECT_EQ(joint_names(xacro), joint_names(urdf));
  EXPECT_EQ(xacro.fixed_casters, urdf.fixed_casters);
  EXPECT_EQ(xacro.link_friction, urdf.link_friction);
  EXPECT_EQ(xacro.joint_effort_limit, urdf.joint_effort_limit);
  for (const auto& [name, link] : urdf.urdf->links_) {
    const auto& other = xacro.urdf->getLink(name);
    ASSERT_TRUE(other) << name;
    EXPECT_NEAR(other->inertial->mass, link->inertial->mass, 1e-12) << name;
    EXPECT_NEAR(other->inertial->ixx, link->inertial->ixx, 1e-15) << name;
    EXPECT_NEAR(other->inertial->iyy, link->inertial->iyy, 1e-15) << name;
    EXPECT_NEAR(other->inertial->izz, link->inertial->izz, 1e-15) << name;
  }
  // What the expansion read besides the main file, for the cache's digest. The YAML
  // comes last: `dims` is evaluated when first used (lazily, as xacro does).
  EXPECT_EQ(xacro.xacro_files,
            (std::vector<fs::path>{kUrdfFolder / "wheel.xacro", kUrdfFolder / "inertia.xacro",
                                   kPackageRoot / "wmr_xacro_description/config/dimensions.yaml"}));
  EXPECT_TRUE(urdf.xacro_files.empty());
}

TEST(XacroRobot, FindOfTheFilesOwnPackageNeedsNoPackageRoot) {
  // $(find wmr_xacro_description) in the package's own files: the package.xml above the
  // xacro names it, so no package_paths and no ROS_PACKAGE_PATH are needed.
  std::vector<std::pair<std::string, std::string>> saved;
  for (const char* name : {"ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"}) {
    if (const char* value = std::getenv(name)) saved.emplace_back(name, value);
    ::unsetenv(name);
  }
  const RobotModel own = load_robot_model(kUrdfFolder / "diffbot.urdf.xacro", RobotLoadOptions{});
  for (const auto& [name, value] : saved) ::setenv(name.c_str(), value.c_str(), 1);
  EXPECT_NEAR(own.total_mass, 11.2, 1e-12);  // dimensions.yaml was found and read
  ASSERT_EQ(own.xacro_files.size(), 3u);
  EXPECT_EQ(own.xacro_files.back(),
            fs::canonical(kPackageRoot / "wmr_xacro_description/config/dimensions.yaml"));
}

TEST(XacroRobot, ArgsChangeTheRobot) {
  const RobotModel skid =
      load_robot_model(kUrdfFolder / "diffbot.urdf.xacro",
                       options({{"use_caster", "false"}, {"payload_mass", "2"}}));
  EXPECT_EQ(joint_names(skid),
            (std::set<std::string>{"skid_joint", "left_wheel_joint", "right_wheel_joint"}));
  EXPECT_NEAR(skid.total_mass, 13.2, 1e-12);  // 11.2 + 2 kg payload on the chassis

  RobotLoadOptions prefixed = options({{"prefix", "r1_"}});
  prefixed.drive_joints = {{"r1_left_wheel_joint"}, {"r1_right_wheel_joint"}};
  const RobotModel second = load_robot_model(kUrdfFolder / "diffbot.urdf.xacro", prefixed);
  EXPECT_TRUE(second.urdf->getLink("r1_base_link"));
  EXPECT_NEAR(second.track_width, 0.36, 1e-12);
}

// xacro ignores an arg the file never names; load_robot_model refuses it (a misspelt arg
// would leave its default), before any check of the URDF, naming the arg for the caller.
TEST(XacroRobot, AnArgTheFileDoesNotNameIsRefused) {
  const fs::path xacro = kUrdfFolder / "diffbot.urdf.xacro";
  try {
    load_robot_model(xacro, options({{"use_castor", "false"}}));
    ADD_FAILURE() << "no error";
  } catch (const UnknownXacroArgError& e) {
    EXPECT_EQ(e.arg(), "use_castor");
    EXPECT_EQ(std::string(e.what()),
              xacro.string() +
                  ": no <xacro:arg name=\"use_castor\"> (it declares prefix, use_caster, "
                  "payload_mass)");
  }
  const fs::path urdf = kUrdfFolder / "diffbot_expanded.urdf";
  try {
    load_robot_model(urdf, options({{"use_caster", "false"}}));
    ADD_FAILURE() << "no error";
  } catch (const UnknownXacroArgError& e) {
    EXPECT_EQ(std::string(e.what()),
              urdf.string() + ": not xacro, so it takes no arg 'use_caster'");
  }
}

class XacroRobotErrors : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(::testing::TempDir()) / "xacro_robot";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  static std::string error_of(const fs::path& file) {
    try {
      load_robot_model(file, options());
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(XacroRobotErrors, ACheckAfterExpansionNamesTheXacroLine) {
  // The negative radius is written in the macro body (line 4), called twice.
  const fs::path file = write("bad_radius.urdf.xacro",
                              "<robot name=\"b\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
                              "  <xacro:macro name=\"wheel\" params=\"side r\">\n"
                              "    <link name=\"${side}\"><collision><geometry>\n"
                              "      <cylinder radius=\"${r}\" length=\"0.1\"/>\n"
                              "    </geometry></collision></link>\n"
                              "  </xacro:macro>\n"
                              "  <link name=\"base_link\"/>\n"
                              "  <xacro:wheel side=\"left\" r=\"0.1\"/>\n"
                              "  <xacro:wheel side=\"right\" r=\"${-0.1}\"/>\n"
                              "</robot>\n");
  EXPECT_EQ(error_of(file), file.string() + ":4: <cylinder radius>: must be >= 0 (got '-0.1')");
}

TEST_F(XacroRobotErrors, AnExpressionErrorInTheRobotFileNamesItsLine) {
  const fs::path file = write("no_property.urdf.xacro",
                              "<?xml version=\"1.0\"?>\n"
                              "<robot name=\"b\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
                              "  <link name=\"base_link\">\n"
                              "    <collision><geometry>\n"
                              "      <cylinder radius=\"${wheel_radius * 2}\" length=\"0.1\"/>\n"
                              "    </geometry></collision>\n"
                              "  </link>\n"
                              "</robot>\n");
  EXPECT_EQ(error_of(file), file.string() + ":5: ${wheel_radius * 2}: no property 'wheel_radius'");
}

TEST_F(XacroRobotErrors, ALiteralDollarBraceLeftByExpansionIsRefused) {
  const fs::path file = write("escaped.urdf.xacro",
                              "<robot name=\"b\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
                              "  <link name=\"$${base}\"/>\n"
                              "</robot>\n");
  EXPECT_EQ(error_of(file),
            file.string() +
                ":2: <link name=\"${base}\">: left in the URDF after xacro expansion "
                "(an unsupported xacro form, or '$${' written for a literal '${')");
}

}  // namespace
}  // namespace wmr
