<?xml version="1.0"?>
<!-- Gazebo friction in the SDF form description packages also write:
     <gazebo reference><collision><surface><friction><ode><mu>, <mu2>. The left wheel grips
     along its rolling direction only (mu 1, mu2 0, as a skid steer's wheels are sometimes
     published), the right has mu 0.8 along and 0.5 across. -->
<robot name="sdf_friction">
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
    <collision>
      <surface>
        <friction>
          <ode>
            <mu>1.0</mu>
            <mu2>0</mu2>
          </ode>
        </friction>
      </surface>
    </collision>
  </gazebo>
  <gazebo reference="right_wheel">
    <collision>
      <surface>
        <friction>
          <ode>
            <mu>0.8</mu>
            <mu2>0.5</mu2>
          </ode>
        </friction>
      </surface>
    </collision>
  </gazebo>
</robot>
