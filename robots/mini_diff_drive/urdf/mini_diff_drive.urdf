<?xml version="1.0"?>
<!-- A 1 kg, 0.2 m differential-drive robot, written in the conventions ROS packages
     publish: a massless base_footprint on the ground under the axle, base_link on the
     axle, package:// meshes in millimetres, the chassis colliding as its mesh's convex
     hull, a ball caster as a sphere on a fixed joint, drive joints turned onto y with
     rpy -1.5708 and axis z, and <limit effort velocity> on the drive joints.
     Masses: chassis 0.9 kg, wheels 2 x 0.037 kg (2.0e-5 kg m^2 about the axle: a 33 mm
     wheel of 37 g), caster 0.01 kg; 0.984 kg in all. -->
<robot name="mini_diff_drive">
  <material name="graphite"><color rgba="0.22 0.24 0.27 1.0"/></material>
  <material name="rubber"><color rgba="0.08 0.08 0.08 1.0"/></material>
  <material name="steel"><color rgba="0.7 0.7 0.72 1.0"/></material>

  <link name="base_footprint"/>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.033" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <visual>
      <origin xyz="-0.02 0 -0.018" rpy="0 0 0"/>
      <geometry>
        <mesh filename="package://mini_diff_drive_description/meshes/base.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="graphite"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 -0.018" rpy="0 0 0"/>
      <geometry>
        <mesh filename="package://mini_diff_drive_description/meshes/base.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
    <inertial>
      <!-- A 0.18 x 0.13 x 0.09 m box of 0.9 kg: I = m (a^2 + b^2) / 12. -->
      <origin xyz="-0.02 0 0.01" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.001875" ixy="0" ixz="0" iyy="0.003038" iyz="0" izz="0.003698"/>
    </inertial>
  </link>

  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.08 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.2" velocity="30.0"/>
  </joint>

  <link name="wheel_left_link">
    <visual>
      <geometry>
        <mesh filename="package://mini_diff_drive_description/meshes/wheel.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
    </collision>
    <inertial>
      <!-- Solid disc: izz = m r^2 / 2 = 2.0e-5, ixx = iyy = m (3 r^2 + h^2) / 12. -->
      <mass value="0.037"/>
      <inertia ixx="1.107e-5" ixy="0" ixz="0" iyy="1.107e-5" iyz="0" izz="2.015e-5"/>
    </inertial>
  </link>

  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.08 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.2" velocity="30.0"/>
  </joint>

  <link name="wheel_right_link">
    <visual>
      <geometry>
        <mesh filename="package://mini_diff_drive_description/meshes/wheel.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
    </collision>
    <inertial>
      <mass value="0.037"/>
      <inertia ixx="1.107e-5" ixy="0" ixz="0" iyy="1.107e-5" iyz="0" izz="2.015e-5"/>
    </inertial>
  </link>

  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.085 0 -0.025" rpy="0 0 0"/>
  </joint>

  <link name="caster_link">
    <visual>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="2.56e-7" ixy="0" ixz="0" iyy="2.56e-7" iyz="0" izz="2.56e-7"/>
    </inertial>
  </link>
</robot>
