<?xml version="1.0"?>
<!-- A 39 kg differential drive on four ball casters, written as description packages
     write one: base_footprint on the ground, base_link above it, wheels as cylinders
     turned by rpy="1.5708 0 0", casters as spheres on fixed joints. caster_drop [m] sets how
     far the casters' balls reach below the wheels' contact plane (0.0001: 0.1 mm below, as
     a published robot had them; negative: above). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="four_caster_bot">
  <xacro:arg name="caster_drop" default="0.0001"/>
  <xacro:property name="wheel_radius" value="0.1"/>
  <xacro:property name="caster_radius" value="0.03"/>
  <xacro:property name="axle_height" value="${wheel_radius}"/>

  <link name="base_footprint"/>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 ${axle_height}" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.5 0.34 0.1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="35.0"/>
      <inertia ixx="0.366" ixy="0" ixz="0" iyy="0.758" iyz="0" izz="1.066"/>
    </inertial>
  </link>

  <xacro:macro name="wheel" params="side y">
    <joint name="${side}_wheel_joint" type="continuous">
      <parent link="base_link"/>
      <child link="${side}_wheel"/>
      <origin xyz="0 ${y} 0" rpy="0 0 0"/>
      <axis xyz="0 1 0"/>
    </joint>
    <link name="${side}_wheel">
      <collision>
        <origin xyz="0 0 0" rpy="1.5708 0 0"/>
        <geometry><cylinder radius="${wheel_radius}" length="0.04"/></geometry>
      </collision>
      <inertial>
        <mass value="1.5"/>
        <inertia ixx="0.0039" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0039"/>
      </inertial>
    </link>
    <gazebo reference="${side}_wheel">
      <mu1>1.0</mu1>
      <mu2>1.0</mu2>
    </gazebo>
  </xacro:macro>
  <xacro:wheel side="left" y="0.21"/>
  <xacro:wheel side="right" y="-0.21"/>

  <!-- Ball casters: the ball's centre caster_radius - caster_drop above the ground. -->
  <xacro:macro name="caster" params="name x y">
    <joint name="${name}_joint" type="fixed">
      <parent link="base_link"/>
      <child link="${name}"/>
      <origin xyz="${x} ${y} ${caster_radius - $(arg caster_drop) - axle_height}"/>
    </joint>
    <link name="${name}">
      <collision><geometry><sphere radius="${caster_radius}"/></geometry></collision>
      <inertial>
        <mass value="0.25"/>
        <inertia ixx="9e-5" ixy="0" ixz="0" iyy="9e-5" iyz="0" izz="9e-5"/>
      </inertial>
    </link>
  </xacro:macro>
  <xacro:caster name="front_left_caster" x="0.2" y="0.12"/>
  <xacro:caster name="front_right_caster" x="0.2" y="-0.12"/>
  <xacro:caster name="rear_left_caster" x="-0.2" y="0.12"/>
  <xacro:caster name="rear_right_caster" x="-0.2" y="-0.12"/>
</robot>
