<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>wmr_test_description</name>
  <version>0.1.0</version>
  <description>Small differential-drive and skid-steer robots that exercise the URDF conventions wmrsim reads (massless footprints, package:// meshes, Gazebo friction) and the mistakes it refuses.</description>
  <maintainer email="maintainers@wmrsim.invalid">wmrsim</maintainer>
  <license>MIT</license>

  <buildtool_depend>ament_cmake</buildtool_depend>

  <exec_depend>urdf</exec_depend>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
