<?xml version="1.0"?>
<!--
  Test data: robots/paper_wmr/paper_wmr.urdf with its caster fixed (swivel and wheel
  joints fixed, the same masses and places) and no visuals: its caster wheel, fixed to the
  chassis and touching the ground, is an ideal ball caster (frictionless, RobotModel::
  fixed_casters) at (0.32, 0), the trailing position, as the planar reference model of
  tests/validation assumes.
-->
<robot name="paper_wmr">

  <!-- Chassis: mass and inertia of the platform less wheels and caster. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0.15578 0 0.1" rpy="0 0 0"/>
      <mass value="29.5"/>
      <inertia ixx="1.2" ixy="0" ixz="0" iyy="2.39" iyz="0" izz="3.14536"/>
    </inertial>
    <collision>
      <origin xyz="0.12 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.70 0.44 0.20"/></geometry>
    </collision>
  </link>

  <!-- Drive wheels: the paper's I_w = 0.08 kg m^2 about the axle holds the drive train; the
       wheel link holds 0.072 and the motor's rotor adds N^2 J_r = 0.0082 (the sized motors,
       sim/drive/motor_sizing.h), 0.080 in all;
       0.36 kg m^2 about a diameter (the paper's k, read as I_m). -->
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.36" ixy="0" ixz="0" iyy="0.072" iyz="0" izz="0.36"/>
    </inertial>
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
  </link>
  <joint name="caster_swivel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_fork"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>

  <link name="caster_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000095" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.000095"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="caster_wheel_joint" type="fixed">
    <parent link="caster_fork"/>
    <child link="caster_wheel"/>
    <origin xyz="-0.03 0 -0.045" rpy="0 0 0"/>
  </joint>
</robot>
