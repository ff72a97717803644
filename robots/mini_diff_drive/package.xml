<?xml version="1.0"?>
<package format="3">
  <name>mini_diff_drive_description</name>
  <version>1.0.0</version>
  <description>A 1 kg, 0.2 m differential-drive robot with a ball caster: the wmrsim example of a small robot described the ROS way (massless base_footprint, package:// meshes, a mesh collision).</description>
  <maintainer email="maintainers@wmrsim.invalid">wmrsim</maintainer>
  <license>MIT</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
</package>
