<?xml version="1.0"?>
<!-- A differential-drive robot written the way ROS description packages publish them:
     a massless base_footprint on the ground, base_link 0.05 m above it on the axle
     (REP 105), a battery fixed to base_link, drive joints turned onto y by rpy -1.5708
     with axis z, wheel links without mass whose mass sits on a rim link fixed to them,
     and a ball caster fixed to base_link that touches the ground.
     The two wheels sit off-centre (y = +0.16 and -0.14, x = 0.02) so that the axle
     centre and track width have to come from the joints. -->
<robot name="footprint_robot">
  <link name="base_footprint"/>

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
      <!-- A 0.3 x 0.2 x 0.06 m box of 2 kg: I = m (a^2 + b^2) / 12. -->
      <origin xyz="-0.05 0 0.03" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.007267" ixy="0" ixz="0" iyy="0.0156" iyz="0" izz="0.021667"/>
    </inertial>
  </link>

  <joint name="battery_joint" type="fixed">
    <parent link="base_link"/>
    <child link="battery_link"/>
    <origin xyz="0.04 0 0.02" rpy="0 0 0"/>
  </joint>

  <link name="battery_link">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="2.0e-4" ixy="0" ixz="0" iyy="3.0e-4" iyz="0" izz="4.0e-4"/>
    </inertial>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0.02 0.16 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1.5" velocity="12.0"/>
  </joint>

  <link name="left_wheel">
    <collision>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="left_rim_joint" type="fixed">
    <parent link="left_wheel"/>
    <child link="left_rim"/>
    <origin xyz="0 0 0.004" rpy="0 0 0"/>
  </joint>

  <link name="left_rim">
    <inertial>
      <!-- A 0.2 kg disc of r = 0.05 m, h = 0.03 m: izz = m r^2 / 2 = 2.5e-4 about the
           axle, ixx = iyy = m (3 r^2 + h^2) / 12 = 1.4e-4. -->
      <mass value="0.2"/>
      <inertia ixx="1.4e-4" ixy="0" ixz="0" iyy="1.4e-4" iyz="0" izz="2.5e-4"/>
    </inertial>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0.02 -0.14 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1.5" velocity="12.0"/>
  </joint>

  <link name="right_wheel">
    <collision>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="right_rim_joint" type="fixed">
    <parent link="right_wheel"/>
    <child link="right_rim"/>
    <origin xyz="0 0 0.004" rpy="0 0 0"/>
  </joint>

  <link name="right_rim">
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
      <!-- A 0.05 kg ball of r = 0.015 m: I = 2 m r^2 / 5. -->
      <mass value="0.05"/>
      <inertia ixx="4.5e-6" ixy="0" ixz="0" iyy="4.5e-6" iyz="0" izz="4.5e-6"/>
    </inertial>
  </link>
</robot>
