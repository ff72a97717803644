<?xml version="1.0"?>
<!--
  The differential-drive robot of the paper's section 3 (see ../README.md for how each
  number maps to a field and what was inferred). Frames: base_link sits at the midpoint
  of the drive axle, x forward, y left, z up; the axle is r = 0.085 m above the ground.
  Totals: m = 34.0 kg; COM 0.140 m ahead of the axle; yaw inertia about the vertical
  through the axle midpoint 4.89 kg m^2.
-->
<robot name="paper_wmr">
  <material name="chassis_blue"><color rgba="0.16 0.38 0.74 1"/></material>
  <material name="tyre_black"><color rgba="0.12 0.12 0.12 1"/></material>
  <material name="hub_white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="caster_grey"><color rgba="0.55 0.55 0.58 1"/></material>

  <!-- Chassis: mass and inertia of the platform less wheels and caster. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0.15578 0 0.1" rpy="0 0 0"/>
      <mass value="29.5"/>
      <inertia ixx="1.2" ixy="0" ixz="0" iyy="2.39" iyz="0" izz="3.14536"/>
    </inertial>
    <visual>
      <origin xyz="0.12 0 0.12" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/chassis_shell.obj"/></geometry>
      <material name="chassis_blue"/>
    </visual>
    <visual>
      <origin xyz="0.12 0 0.2205" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/heading_arrow.obj"/></geometry>
      <material name="hub_white"/>
    </visual>
    <collision>
      <origin xyz="0.12 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.70 0.44 0.20"/></geometry>
    </collision>
  </link>

  <!-- Drive wheels: the paper's I_w = 0.08 kg m^2 about the axle holds the drive train; the
       wheel link holds 0.072 and the motor's rotor adds N^2 J_r = 0.0082 (motors sized for
       the default floor, mu 0.8, sim/drive/motor_sizing.h), 0.080 in all;
       0.36 kg m^2 about a diameter (the paper's k, read as I_m). -->
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.36" ixy="0" ixz="0" iyy="0.072" iyz="0" izz="0.36"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel_tyre.obj"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel_hub.obj"/></geometry>
      <material name="hub_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel_marker.obj"/></geometry>
      <material name="marker_orange"><color rgba="0.95 0.45 0.05 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.085" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.252 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.36" ixy="0" ixz="0" iyy="0.072" iyz="0" izz="0.36"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel_tyre.obj"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel_hub.obj"/></geometry>
      <material name="hub_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel_marker.obj"/></geometry>
      <material name="marker_orange"><color rgba="0.95 0.45 0.05 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.085" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.252 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- Front swivel caster: a fork on a vertical swivel 0.35 m ahead of the axle and a
       0.04 m wheel trailing 0.03 m behind the swivel axis. -->
  <link name="caster_fork">
    <inertial>
      <origin xyz="-0.015 0 -0.02" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="-0.015 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.05"/></geometry>
      <material name="caster_grey"/>
    </visual>
  </link>
  <joint name="caster_swivel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="caster_fork"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="caster_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000095" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.000095"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.03"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="caster_wheel_joint" type="continuous">
    <parent link="caster_fork"/>
    <child link="caster_wheel"/>
    <origin xyz="-0.03 0 -0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
