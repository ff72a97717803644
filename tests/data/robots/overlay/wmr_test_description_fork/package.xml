<?xml version="1.0"?>
<package format="3">
  <!-- A fork of wmr_test_description under the same package name in a second root: the
       root searched first decides which one package:// finds. -->
  <name>
    wmr_test_description
  </name>
  <version>0.2.0</version>
  <description>A fork of wmr_test_description.</description>
  <maintainer email="maintainers@wmrsim.invalid">wmrsim</maintainer>
  <license>MIT</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
