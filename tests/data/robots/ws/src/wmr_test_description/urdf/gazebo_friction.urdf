<?xml version="1.0"?>
<!-- Gazebo friction as description packages write it: <mu1>/<mu2> text for the left
     wheel, mu1 alone for the right (mu2 then equals it), the older value="" form for
     the chassis, and a plugin block without a reference that carries no friction. -->
<robot name="gazebo_friction">
  <link name="base_link">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.15 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="left_wheel">
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.05" length="0.02"/></geometry>
    </collision>
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="6.6e-5" ixy="0" ixz="0" iyy="1.25e-4" iyz="0" izz="6.6e-5"/>
    </inertial>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.15 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="right_wheel">
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.05" length="0.02"/></geometry>
    </collision>
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="6.6e-5" ixy="0" ixz="0" iyy="1.25e-4" iyz="0" izz="6.6e-5"/>
    </inertial>
  </link>

  <gazebo reference="left_wheel">
    <mu1>1.2</mu1>
    <mu2>0.9</mu2>
    <kp>1000000.0</kp>
  </gazebo>
  <gazebo reference="right_wheel">
    <mu1>0.7</mu1>
  </gazebo>
  <gazebo reference="base_link">
    <mu1 value="0.3"/>
    <mu2 value="0.25"/>
    <material>Gazebo/Grey</material>
  </gazebo>
  <gazebo>
    <plugin name="diff_drive" filename="libgazebo_ros_diff_drive.so">
      <left_joint>left_wheel_joint</left_joint>
      <right_joint>right_wheel_joint</right_joint>
    </plugin>
  </gazebo>
</robot>
