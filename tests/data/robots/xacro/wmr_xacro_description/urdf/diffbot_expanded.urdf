<?xml version="1.0"?>
<!-- diffbot.urdf.xacro expanded by hand with the default args (prefix "", use_caster
     true, payload_mass 0): the numbers worked out from config/dimensions.yaml.
     Chassis 0.4 x 0.3 x 0.1 m, 10 kg: ixx = 10 (0.3^2 + 0.1^2) / 12 = 0.083333,
     iyy = 10 (0.4^2 + 0.1^2) / 12 = 0.141667, izz = 10 (0.4^2 + 0.3^2) / 12 = 0.208333.
     Wheel r = 0.08 m, h = 0.04 m, 0.5 kg: ixx = izz = 0.5 (3 r^2 + h^2) / 12 = 0.00086667,
     iyy = 0.5 r^2 / 2 = 0.0016. Caster ball r = 0.03 m, 0.2 kg: 2 m r^2 / 5 = 7.2e-05.
     Track 0.36 m: the wheel joints at y = +-0.18. -->
<robot name="wmr_xacro_diffbot">
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><box size="0.4 0.3 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><box size="0.4 0.3 0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="10.0"/>
      <inertia ixx="0.083333333333333333" ixy="0" ixz="0" iyy="0.14166666666666667" iyz="0"
               izz="0.20833333333333333"/>
    </inertial>
  </link>

  <link name="left_wheel">
    <visual>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
    </collision>
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.00086666666666666667" ixy="0" ixz="0" iyy="0.0016" iyz="0"
               izz="0.00086666666666666667"/>
    </inertial>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.18 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="5.0" velocity="20.0"/>
  </joint>
  <gazebo reference="left_wheel">
    <mu1>1.0</mu1>
    <mu2>1.0</mu2>
  </gazebo>

  <link name="right_wheel">
    <visual>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
    </collision>
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.00086666666666666667" ixy="0" ixz="0" iyy="0.0016" iyz="0"
               izz="0.00086666666666666667"/>
    </inertial>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.18 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="5.0" velocity="20.0"/>
  </joint>
  <gazebo reference="right_wheel">
    <mu1>1.0</mu1>
    <mu2>1.0</mu2>
  </gazebo>

  <link name="caster">
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="7.2e-05" ixy="0" ixz="0" iyy="7.2e-05" iyz="0" izz="7.2e-05"/>
    </inertial>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.15 0 -0.05"/>
  </joint>
</robot>
