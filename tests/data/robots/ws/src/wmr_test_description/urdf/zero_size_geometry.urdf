<?xml version="1.0"?>
<!-- A differential-drive robot with the zero-size placeholders published descriptions
     carry: an empty box drawn on base_footprint, a laser frame whose first visual is a
     cylinder of zero radius and length (its second is real), and an IMU frame colliding
     as a sphere of zero radius. RViz and Gazebo load it; each placeholder draws and
     collides nothing. -->
<robot name="zero_size_geometry">
  <link name="base_footprint">
    <visual>
      <geometry><box size="0 0 0"/></geometry>
    </visual>
  </link>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <visual>
      <origin xyz="-0.05 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.3 0.2 0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.05 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.3 0.2 0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.05 0 0.03" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.007267" ixy="0" ixz="0" iyy="0.0156" iyz="0" izz="0.021667"/>
    </inertial>
  </link>

  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_link"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>

  <link name="laser_link">
    <visual>
      <geometry><cylinder radius="0" length="0"/></geometry>
    </visual>
    <visual>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </visual>
  </link>

  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>

  <link name="imu_link">
    <collision>
      <geometry><sphere radius="0"/></geometry>
    </collision>
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.15 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="left_wheel">
    <visual>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1.4e-4" ixy="0" ixz="0" iyy="1.4e-4" iyz="0" izz="2.5e-4"/>
    </inertial>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.15 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="right_wheel">
    <visual>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1.4e-4" ixy="0" ixz="0" iyy="1.4e-4" iyz="0" izz="2.5e-4"/>
    </inertial>
  </link>

  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.2 0 -0.035" rpy="0 0 0"/>
  </joint>

  <link name="caster_link">
    <collision>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="4.5e-6" ixy="0" ixz="0" iyy="4.5e-6" iyz="0" izz="4.5e-6"/>
    </inertial>
  </link>
</robot>
