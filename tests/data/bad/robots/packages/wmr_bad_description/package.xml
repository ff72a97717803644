<?xml version="1.0"?>
<package format="3">
  <name>wmr_bad_description</name>
  <version>0.1.0</version>
  <description>Meshes for the broken robots of the bad-input corpus.</description>
  <maintainer email="maintainers@wmrsim.invalid">wmrsim</maintainer>
  <license>MIT</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
