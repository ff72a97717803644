<?xml version="1.0"?>
<!-- A four-wheel skid-steer robot in the conventions ROS packages publish: base_link at the
     body's centre with its mass, four continuous wheel joints turning about y, a body that
     collides as its mesh's convex hull, wheels as cylinders, package:// meshes in mm.
     Body 12 kg (a 0.5 x 0.3 x 0.15 m box), wheels 4 x 0.8 kg of radius 0.1 m
     (iyy = m r^2 / 2 = 0.004 kg m^2 about the axle), 15.2 kg in all. Wheelbase 0.30 m,
     track 0.36 m (the wheels' inner faces flush with the body's sides): the wheels skid
     sideways when it turns, and under Coulomb friction with even load it turns as a
     differential drive of track (1 + (L/B)^2) B = 1.69 B = 0.61 m would. -->
<robot name="skid_steer">
  <material name="safety_yellow"><color rgba="0.95 0.75 0.1 1.0"/></material>
  <material name="rubber"><color rgba="0.08 0.08 0.08 1.0"/></material>

  <link name="base_link">
    <visual>
      <geometry>
        <mesh filename="package://skid_steer_description/meshes/body.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="safety_yellow"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://skid_steer_description/meshes/body.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="12.0"/>
      <inertia ixx="0.1125" ixy="0" ixz="0" iyy="0.2725" iyz="0" izz="0.34"/>
    </inertial>
  </link>

  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel"/>
    <origin xyz="0.15 0.18 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="20.0" velocity="20.0"/>
  </joint>

  <link name="front_left_wheel">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://skid_steer_description/meshes/wheel.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.1" length="0.06"/></geometry>
    </collision>
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.00224" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.00224"/>
    </inertial>
  </link>

  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <origin xyz="-0.15 0.18 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="20.0" velocity="20.0"/>
  </joint>

  <link name="rear_left_wheel">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://skid_steer_description/meshes/wheel.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.1" length="0.06"/></geometry>
    </collision>
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.00224" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.00224"/>
    </inertial>
  </link>

  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_right_wheel"/>
    <origin xyz="0.15 -0.18 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="20.0" velocity="20.0"/>
  </joint>

  <link name="front_right_wheel">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://skid_steer_description/meshes/wheel.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.1" length="0.06"/></geometry>
    </collision>
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.00224" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.00224"/>
    </inertial>
  </link>

  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <origin xyz="-0.15 -0.18 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="20.0" velocity="20.0"/>
  </joint>

  <link name="rear_right_wheel">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://skid_steer_description/meshes/wheel.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.1" length="0.06"/></geometry>
    </collision>
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.00224" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.00224"/>
    </inertial>
  </link>
</robot>
