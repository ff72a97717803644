<?xml version="1.0"?>
<package format="3">
  <name>wmr_retired_description</name>
  <version>0.1.0</version>
  <description>A package the workspace hides with CATKIN_IGNORE in its parent folder.</description>
  <maintainer email="maintainers@wmrsim.invalid">wmrsim</maintainer>
  <license>MIT</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
</package>
