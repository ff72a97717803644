<?xml version="1.0"?>
<!-- Inertia of solid shapes about their centres. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- A box of sides x, y, z. -->
  <xacro:macro name="box_inertia" params="m x y z">
    <mass value="${m}"/>
    <inertia ixx="${m * (y*y + z*z) / 12}" ixy="0" ixz="0"
             iyy="${m * (x*x + z*z) / 12}" iyz="0"
             izz="${m * (x*x + y*y) / 12}"/>
  </xacro:macro>

  <!-- A cylinder of radius r and length h whose axis is the link's y axis (a wheel). -->
  <xacro:macro name="wheel_inertia" params="m r h">
    <mass value="${m}"/>
    <inertia ixx="${m * (3*r*r + h*h) / 12}" ixy="0" ixz="0"
             iyy="${m * r**2 / 2}" iyz="0"
             izz="${m * (3*r*r + h*h) / 12}"/>
  </xacro:macro>

  <xacro:macro name="sphere_inertia" params="m r">
    <mass value="${m}"/>
    <xacro:property name="i" value="${2 * m * r * r / 5}"/>
    <inertia ixx="${i}" ixy="0" ixz="0" iyy="${i}" iyz="0" izz="${i}"/>
  </xacro:macro>

  <!-- The same geometry drawn and collided with: **geometry is the <geometry>'s content. -->
  <xacro:macro name="visual_and_collision" params="material:='grey' *origin **geometry">
    <visual>
      <xacro:insert_block name="origin"/>
      <geometry><xacro:insert_block name="geometry"/></geometry>
      <material name="${material}"/>
    </visual>
    <collision>
      <xacro:insert_block name="origin"/>
      <geometry><xacro:insert_block name="geometry"/></geometry>
    </collision>
  </xacro:macro>
</robot>
