<?xml version="1.0"?>
<package format="3">
  <name>wmr_xacro_description</name>
  <version>0.1.0</version>
  <description>A differential-drive test robot written as xacro, split the way published
    description packages split theirs: a main file, macro files, a YAML of dimensions.</description>
  <maintainer email="wmrsim@example.com">wmrsim</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>xacro</exec_depend>
  <export><build_type>ament_cmake</build_type></export>
</package>
