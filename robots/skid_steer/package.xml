<?xml version="1.0"?>
<package format="3">
  <name>skid_steer_description</name>
  <version>1.0.0</version>
  <description>A 15 kg four-wheel skid-steer robot: the wmrsim example of a drive with several driven joints a side.</description>
  <maintainer email="maintainers@wmrsim.invalid">wmrsim</maintainer>
  <license>MIT</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
</package>
