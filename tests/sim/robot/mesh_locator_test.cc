// Tests MeshLocator: package:// found the way rospack and catkin crawl package roots
// (extra roots, then ROS_PACKAGE_PATH, then AMENT_PREFIX_PATH), file://, plain paths, and
// the messages for what it cannot resolve.
#include "sim/robot/mesh_locator.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace wmr {
namespace {

namespace fs = std::filesystem;

// tests/data/robots: ws/src holds wmr_test_description (in a folder of that name), a
// CATKIN_IGNOREd retired_stack/wmr_retired_description and a hidden
// .wmr_scratch/wmr_hidden_description; overlay/ holds a second wmr_test_description in a
// folder named wmr_test_description_fork.
const fs::path kData = fs::path(WMRSIM_SOURCE_DIR) / "tests/data/robots";
const fs::path kWorkspace = kData / "ws";
const fs::path kOverlay = kData / "overlay";
const fs::path kTestPackage = kWorkspace / "src/wmr_test_description";
const fs::path kForkPackage = kOverlay / "wmr_test_description_fork";
const fs::path kUrdf = kTestPackage / "urdf/mesh_robot.urdf";

/// Sets (or unsets, with nullopt) an environment variable for the guard's lifetime.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

/// Every test starts from an environment without ROS package roots, so that the machine
/// running the tests cannot add packages or change messages.
class MeshLocatorTest : public ::testing::Test {
 protected:
  ScopedEnv ros_{"ROS_PACKAGE_PATH", std::nullopt};
  ScopedEnv ament_{"AMENT_PREFIX_PATH", std::nullopt};

  /// A fresh scratch folder for this test.
  static fs::path scratch() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(::testing::TempDir()) / "mesh_locator" / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
  }
  static void write_package(const fs::path& folder, const std::string& name) {
    fs::create_directories(folder);
    std::ofstream(folder / "package.xml")
        << "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name>" << name
        << "</name>\n  <version>0.0.1</version>\n</package>\n";
  }
};

TEST_F(MeshLocatorTest, PackageUriResolvesThroughAnExtraRoot) {
  MeshLocator locator({kWorkspace}, kUrdf);
  const MeshLocator::Result result =
      locator.locate("package://wmr_test_description/meshes/box_binary.stl");
  ASSERT_TRUE(result.file) << result.why_not;
  EXPECT_EQ(*result.file, kTestPackage / "meshes/box_binary.stl");
  EXPECT_TRUE(fs::is_regular_file(*result.file));
}

TEST_F(MeshLocatorTest, PackageIsFoundByItsPackageXmlNameNotItsFolderName) {
  // The fork's folder is wmr_test_description_fork; its package.xml says
  // wmr_test_description (with whitespace around the name, which is trimmed).
  EXPECT_EQ(package_name(kForkPackage), "wmr_test_description");
  MeshLocator locator({kOverlay}, kUrdf);
  const MeshLocator::Result result =
      locator.locate("package://wmr_test_description/meshes/box_binary.stl");
  ASSERT_TRUE(result.file) << result.why_not;
  EXPECT_EQ(*result.file, kForkPackage / "meshes/box_binary.stl");
  // A folder name is not a package name.
  EXPECT_FALSE(locator.locate("package://wmr_test_description_fork/meshes/box_binary.stl").file);
}

TEST_F(MeshLocatorTest, PackageUriResolvesThroughRosPackagePath) {
  // ROS_PACKAGE_PATH is colon-separated; a root that does not exist is skipped, empty
  // entries are dropped.
  const std::string list = "/nonexistent/wmr_root::" + kWorkspace.string();
  const ScopedEnv env("ROS_PACKAGE_PATH", list);
  MeshLocator locator({}, kUrdf);
  ASSERT_EQ(locator.roots().size(), 2u);
  EXPECT_EQ(locator.roots()[0], fs::path("/nonexistent/wmr_root"));
  EXPECT_EQ(locator.roots()[1], kWorkspace);
  const MeshLocator::Result result =
      locator.locate("package://wmr_test_description/meshes/wheel_octagon.stl");
  ASSERT_TRUE(result.file) << result.why_not;
  EXPECT_EQ(*result.file, kTestPackage / "meshes/wheel_octagon.stl");
}

TEST_F(MeshLocatorTest, RosPackagePathIsRestoredAfterTheTest) {
  // The fixture unset it; a guard set inside a test must not leak into the next.
  { const ScopedEnv env("ROS_PACKAGE_PATH", kWorkspace.string()); }
  EXPECT_EQ(std::getenv("ROS_PACKAGE_PATH"), nullptr);
  MeshLocator locator({}, kUrdf);
  EXPECT_TRUE(locator.roots().empty());
}

TEST_F(MeshLocatorTest, TheFirstRootThatHasThePackageWins) {
  const std::string uri = "package://wmr_test_description/meshes/box_ascii.stl";
  {
    MeshLocator locator({kWorkspace, kOverlay}, kUrdf);
    EXPECT_EQ(locator.locate(uri).file, kTestPackage / "meshes/box_ascii.stl");
  }
  {
    MeshLocator locator({kOverlay, kWorkspace}, kUrdf);
    EXPECT_EQ(locator.locate(uri).file, kForkPackage / "meshes/box_ascii.stl");
  }
  {
    // Extra roots come before ROS_PACKAGE_PATH.
    const ScopedEnv env("ROS_PACKAGE_PATH", kWorkspace.string());
    MeshLocator locator({kOverlay}, kUrdf);
    EXPECT_EQ(locator.locate(uri).file, kForkPackage / "meshes/box_ascii.stl");
  }
}

TEST_F(MeshLocatorTest, CatkinIgnoreHidesThePackagesBelowIt) {
  // ws/src/retired_stack holds CATKIN_IGNORE and, below it, a valid package.
  ASSERT_TRUE(fs::is_regular_file(kWorkspace / "src/retired_stack/CATKIN_IGNORE"));
  ASSERT_EQ(package_name(kWorkspace / "src/retired_stack/wmr_retired_description"),
            "wmr_retired_description");
  MeshLocator locator({kWorkspace}, kUrdf);
  const MeshLocator::Result result =
      locator.locate("package://wmr_retired_description/meshes/base.stl");
  EXPECT_FALSE(result.file);
  EXPECT_EQ(result.why_not, "no package 'wmr_retired_description' under the package roots (" +
                                kWorkspace.string() + ")");
  // The same package is found when its own folder is the root below the ignore marker.
  MeshLocator below({kWorkspace / "src/retired_stack/wmr_retired_description"}, kUrdf);
  EXPECT_TRUE(below.locate("package://wmr_retired_description/meshes/base.stl").file);
}

TEST_F(MeshLocatorTest, ColconAndAmentIgnoreHideThePackagesBelowThemToo) {
  for (const char* marker : {"COLCON_IGNORE", "AMENT_IGNORE"}) {
    const fs::path root = scratch() / marker;
    write_package(root / "src/stack/wmr_marked_description", "wmr_marked_description");
    MeshLocator unmarked({root}, kUrdf);
    EXPECT_TRUE(unmarked.locate("package://wmr_marked_description/m.stl").file) << marker;
    std::ofstream(root / "src/stack" / marker);
    MeshLocator marked({root}, kUrdf);
    EXPECT_FALSE(marked.locate("package://wmr_marked_description/m.stl").file) << marker;
  }
}

TEST_F(MeshLocatorTest, HiddenFoldersAreNotCrawled) {
  ASSERT_EQ(package_name(kWorkspace / "src/.wmr_scratch/wmr_hidden_description"),
            "wmr_hidden_description");
  MeshLocator locator({kWorkspace}, kUrdf);
  EXPECT_FALSE(locator.locate("package://wmr_hidden_description/meshes/base.stl").file);
}

TEST_F(MeshLocatorTest, APackageFolderIsNotDescendedIntoFurther) {
  // rospack: a package.xml ends the descent, so a package nested in another is not one.
  const fs::path root = scratch();
  write_package(root / "outer_description", "outer_description");
  write_package(root / "outer_description/vendor/inner_description", "inner_description");
  MeshLocator locator({root}, kUrdf);
  EXPECT_EQ(locator.locate("package://outer_description/meshes/a.stl").file,
            root / "outer_description/meshes/a.stl");
  EXPECT_FALSE(locator.locate("package://inner_description/meshes/a.stl").file);
}

TEST_F(MeshLocatorTest, AmentPrefixPathShareFoldersAreSearchedAfterTheRoots) {
  // An ament install: PREFIX/share/NAME/package.xml. Its share folder is only a package
  // when package.xml names it.
  const fs::path prefix = scratch() / "install";
  write_package(prefix / "share/wmr_installed_description", "wmr_installed_description");
  write_package(prefix / "share/wmr_renamed_description", "wmr_other_name");
  write_package(prefix / "share/wmr_test_description", "wmr_test_description");
  const ScopedEnv env("AMENT_PREFIX_PATH", "/nonexistent/wmr_prefix:" + prefix.string());
  MeshLocator locator({kWorkspace}, kUrdf);
  EXPECT_EQ(locator.locate("package://wmr_installed_description/meshes/a.stl").file,
            prefix / "share/wmr_installed_description/meshes/a.stl");
  EXPECT_FALSE(locator.locate("package://wmr_renamed_description/meshes/a.stl").file);
  // A crawled root holding the package wins over an installed one.
  EXPECT_EQ(locator.locate("package://wmr_test_description/meshes/a.stl").file,
            kTestPackage / "meshes/a.stl");
}

TEST_F(MeshLocatorTest, FileUriIsThatPath) {
  MeshLocator locator({}, kUrdf);
  const fs::path mesh = kTestPackage / "meshes/box_binary.stl";
  EXPECT_EQ(locator.locate("file://" + mesh.string()).file, mesh);
  // Resolving does not check that the file exists.
  EXPECT_EQ(locator.locate("file:///opt/robot/meshes/absent.stl").file,
            fs::path("/opt/robot/meshes/absent.stl"));
}

TEST_F(MeshLocatorTest, PlainPathsAreRelativeToTheUrdfsFolderUnlessAbsolute) {
  MeshLocator locator({}, kUrdf);
  const MeshLocator::Result relative = locator.locate("../meshes/box_ascii.stl");
  ASSERT_TRUE(relative.file);
  EXPECT_EQ(relative.file->lexically_normal(), kTestPackage / "meshes/box_ascii.stl");
  EXPECT_TRUE(fs::is_regular_file(*relative.file));
  EXPECT_EQ(locator.locate("chassis.stl").file, kTestPackage / "urdf/chassis.stl");
  EXPECT_EQ(locator.locate("/opt/robot/chassis.stl").file, fs::path("/opt/robot/chassis.stl"));
}

TEST_F(MeshLocatorTest, OtherSchemesAreRefusedNamingTheScheme) {
  MeshLocator locator({kWorkspace}, kUrdf);
  const MeshLocator::Result http = locator.locate("http://example.com/meshes/base.stl");
  EXPECT_FALSE(http.file);
  EXPECT_EQ(http.why_not, "unsupported URI scheme 'http://' (use package://, file:// or a path)");
  const MeshLocator::Result model = locator.locate("model://wmr_robot/meshes/base.dae");
  EXPECT_FALSE(model.file);
  EXPECT_EQ(model.why_not, "unsupported URI scheme 'model://' (use package://, file:// or a path)");
}

TEST_F(MeshLocatorTest, AMissingPackageNamesItAndTheRootsSearched) {
  {
    MeshLocator locator({kWorkspace, kOverlay}, kUrdf);
    const MeshLocator::Result result =
        locator.locate("package://wmr_absent_description/meshes/base.stl");
    EXPECT_FALSE(result.file);
    EXPECT_EQ(result.why_not, "no package 'wmr_absent_description' under the package roots (" +
                                  kWorkspace.string() + ":" + kOverlay.string() + ")");
  }
  {
    MeshLocator locator({}, kUrdf);
    EXPECT_EQ(locator.locate("package://wmr_absent_description/meshes/base.stl").why_not,
              "no package 'wmr_absent_description' under the package roots (none: set "
              "ROS_PACKAGE_PATH or package_paths)");
  }
}

TEST_F(MeshLocatorTest, ARootNamedTwiceIsSearchedOnce) {
  const ScopedEnv ros("ROS_PACKAGE_PATH", kWorkspace.string() + ":" + kWorkspace.string() + "/");
  MeshLocator locator({kWorkspace, kWorkspace / ".", kOverlay, kWorkspace / "src" / ".."}, kUrdf);
  ASSERT_EQ(locator.roots().size(), 2u);
  EXPECT_EQ(locator.roots()[0], kWorkspace);
  EXPECT_EQ(locator.roots()[1], kOverlay);
  EXPECT_EQ(locator.locate("package://wmr_absent_description/meshes/base.stl").why_not,
            "no package 'wmr_absent_description' under the package roots (" + kWorkspace.string() +
                ":" + kOverlay.string() + ")");
}

TEST_F(MeshLocatorTest, TheCrawlStopsAfterItsFolderBudgetInAllRootsTogether) {
  // Ten links back to their own folder: 10^8 folders within kMaxCrawlDepth, so the first
  // root takes the whole budget and the second, which has the package, is not reached.
  const fs::path loops = scratch() / "loops";
  fs::create_directories(loops);
  for (int i = 0; i < 10; ++i) fs::create_directory_symlink(".", loops / ("l" + std::to_string(i)));
  // A URDF outside the package, which would otherwise resolve it as its own.
  MeshLocator locator({loops, kWorkspace}, loops.parent_path() / "robot.urdf");
  const MeshLocator::Result result = locator.locate("package://wmr_test_description/x.stl");
  EXPECT_FALSE(result.file);
  EXPECT_EQ(result.why_not, "no package 'wmr_test_description' under the package roots (" +
                                loops.string() + ":" + kWorkspace.string() + "); the search " +
                                "stopped after " + std::to_string(MeshLocator::kMaxCrawlFolders) +
                                " folders");
}

TEST_F(MeshLocatorTest, AnOversizedPackageXmlIsNotRead) {
  const fs::path root = scratch();
  write_package(root / "big", "wmr_big_description");
  fs::resize_file(root / "big" / "package.xml", kMaxPackageXmlBytes + 1);
  EXPECT_EQ(package_name(root / "big"), "");
  write_package(root / "small", "wmr_small_description");
  EXPECT_EQ(package_name(root / "small"), "wmr_small_description");
}

TEST_F(MeshLocatorTest, TheUrdfsOwnPackageResolvesWithNoRootSet) {
  // mesh_robot.urdf lies in wmr_test_description/urdf; its package.xml, one folder up, says
  // wmr_test_description. No extra root, no ROS_PACKAGE_PATH (the fixture unset it).
  MeshLocator locator({}, kUrdf);
  ASSERT_TRUE(locator.roots().empty());
  const MeshLocator::Result mesh =
      locator.locate("package://wmr_test_description/meshes/wheel_octagon.stl");
  ASSERT_TRUE(mesh.file) << mesh.why_not;
  EXPECT_EQ(*mesh.file, fs::canonical(kTestPackage) / "meshes/wheel_octagon.stl");
  EXPECT_EQ(locator.refusal(*mesh.file), std::nullopt);
  // xacro's $(find NAME) goes through the same lookup.
  const MeshLocator::Result package = locator.locate_package("wmr_test_description");
  ASSERT_TRUE(package.file) << package.why_not;
  EXPECT_EQ(*package.file, fs::canonical(kTestPackage));
  // Only its own name: another package still needs a root.
  EXPECT_EQ(locator.locate("package://wmr_absent_description/meshes/base.stl").why_not,
            "no package 'wmr_absent_description' under the package roots (none: set "
            "ROS_PACKAGE_PATH or package_paths)");
}

TEST_F(MeshLocatorTest, ARootThatHoldsThePackageStillWinsOverTheUrdfsOwn) {
  MeshLocator locator({kOverlay}, kUrdf);
  EXPECT_EQ(locator.locate("package://wmr_test_description/meshes/box_ascii.stl").file,
            kForkPackage / "meshes/box_ascii.stl");
}

TEST_F(MeshLocatorTest, TheUrdfsOwnPackageKeepsTheContainmentRules) {
  // A package whose mesh links to a file outside it: resolved, then refused as before.
  const fs::path root = scratch();
  const fs::path package = root / "wmr_own_description";
  write_package(package, "wmr_own_description");
  fs::create_directories(package / "urdf");
  fs::create_directories(package / "meshes");
  std::ofstream(root / "secret.stl") << "solid s\nendsolid s\n";
  fs::create_symlink(root / "secret.stl", package / "meshes" / "link.stl");
  MeshLocator locator({}, package / "urdf" / "robot.urdf");
  const MeshLocator::Result escaped =
      locator.locate("package://wmr_own_description/meshes/link.stl");
  ASSERT_TRUE(escaped.file) << escaped.why_not;
  const std::optional<std::string> refused = locator.refusal(*escaped.file);
  ASSERT_TRUE(refused);
  EXPECT_NE(refused->find("outside the robot's folder, its package and the package roots"),
            std::string::npos)
      << *refused;
  // A package.xml without a <name> gives no package.
  const fs::path nameless = root / "nameless";
  fs::create_directories(nameless / "urdf");
  std::ofstream(nameless / "package.xml") << "<package format=\"3\"></package>\n";
  MeshLocator unnamed({}, nameless / "urdf" / "robot.urdf");
  EXPECT_FALSE(unnamed.locate_package("").file);
  EXPECT_FALSE(unnamed.locate("package://nameless/meshes/a.stl").file);
}

TEST_F(MeshLocatorTest, APackageUriWithoutAPathIsRefused) {
  MeshLocator locator({kWorkspace}, kUrdf);
  EXPECT_EQ(locator.locate("package://wmr_test_description").why_not,
            "expected package://NAME/path");
  EXPECT_EQ(locator.locate("package:///meshes/base.stl").why_not, "expected package://NAME/path");
}

}  // namespace
}  // namespace wmr
