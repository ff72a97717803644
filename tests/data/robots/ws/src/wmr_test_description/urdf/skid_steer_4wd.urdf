<?xml version="1.0"?>
<!-- A four-wheel skid-steer robot with its wheels placed unevenly, so that the axle centre
     and the track width have to be the means of each side's joints:
     left joints at (0.2, 0.2) and (-0.1, 0.22), right joints at (0.2, -0.21) and
     (-0.1, -0.21), all 0.02 m below base_link; wheels of r = 0.08 m, the rear ones lighter
     about their axle (0.003 against 0.004 kg m^2). -->
<robot name="skid_steer_4wd">
  <link name="base_link">
    <collision>
      <geometry><box size="0.5 0.3 0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="10.0"/>
      <inertia ixx="0.0833" ixy="0" ixz="0" iyy="0.2167" iyz="0" izz="0.2833"/>
    </inertial>
  </link>

  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel"/>
    <origin xyz="0.2 0.2 -0.02"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_left_wheel">
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.05"/></geometry>
    </collision>
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0025"/>
    </inertial>
  </link>

  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <origin xyz="-0.1 0.22 -0.02"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_left_wheel">
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.05"/></geometry>
    </collision>
    <inertial>
      <mass value="0.75"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.0019"/>
    </inertial>
  </link>

  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_right_wheel"/>
    <origin xyz="0.2 -0.21 -0.02"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_right_wheel">
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.05"/></geometry>
    </collision>
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0025"/>
    </inertial>
  </link>

  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <origin xyz="-0.1 -0.21 -0.02"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_right_wheel">
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.05"/></geometry>
    </collision>
    <inertial>
      <mass value="0.75"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.0019"/>
    </inertial>
  </link>
</robot>
