<?xml version="1.0"?>
<!-- A differential-drive robot whose geometry is all package:// meshes, in millimetres
     as CAD exports them (scale 0.001):
     - the chassis draws as a box (box_binary.stl, binary STL) and collides as a wedge
       (chassis_wedge.stl, binary STL): in base_link's x-z plane its outline is
       (0.04, -0.03) (0.04, 0.03) (-0.16, 0.03) (-0.16, 0.01) (-0.06, -0.03) m, 0.12 m
       wide; base_link is on the axle, so the wedge's lowest edge is 0.01 m above ground;
     - the wheels draw and collide as an octagonal prism (wheel_octagon.stl, ASCII STL)
       of circumradius 0.04 m and width 0.06 m, axle along the mesh's z, turned onto y by
       rpy 1.5708;
     - a sensor on a fixed mast draws as a small box (box_ascii.stl, ASCII STL).
     Masses: chassis 1.0 kg at (-0.03, 0, 0.01), wheels 2 x 0.1 kg, sensor 0.05 kg:
     1.25 kg, its centre of mass behind the axle, so the robot rests on its wheels and the
     wedge's edge at (-0.06, -0.03). -->
<robot name="mesh_robot">
  <link name="base_link">
    <visual>
      <origin xyz="-0.06 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="package://wmr_test_description/meshes/box_binary.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://wmr_test_description/meshes/chassis_wedge.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
    <inertial>
      <!-- A 0.2 x 0.12 x 0.06 m box of 1 kg: I = m (a^2 + b^2) / 12. -->
      <origin xyz="-0.03 0 0.01" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0036333" iyz="0" izz="0.0045333"/>
    </inertial>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="left_wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://wmr_test_description/meshes/wheel_octagon.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://wmr_test_description/meshes/wheel_octagon.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
    <inertial>
      <!-- About a disc of 0.1 kg, r = 0.04 m, h = 0.06 m: iyy = m r^2 / 2 about the axle,
           ixx = izz = m (3 r^2 + h^2) / 12. -->
      <mass value="0.1"/>
      <inertia ixx="7.0e-5" ixy="0" ixz="0" iyy="8.0e-5" iyz="0" izz="7.0e-5"/>
    </inertial>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.1 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="right_wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://wmr_test_description/meshes/wheel_octagon.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry>
        <mesh filename="package://wmr_test_description/meshes/wheel_octagon.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="7.0e-5" ixy="0" ixz="0" iyy="8.0e-5" iyz="0" izz="7.0e-5"/>
    </inertial>
  </link>

  <joint name="sensor_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sensor_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>

  <link name="sensor_link">
    <visual>
      <geometry>
        <mesh filename="package://wmr_test_description/meshes/box_ascii.stl" scale="0.0002 0.0002 0.0002"/>
      </geometry>
    </visual>
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="1.0e-6" ixy="0" ixz="0" iyy="1.0e-6" iyz="0" izz="1.0e-6"/>
    </inertial>
  </link>
</robot>
