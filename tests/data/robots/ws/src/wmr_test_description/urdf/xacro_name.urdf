<?xml version="1.0"?>
<!-- A xacro file saved as .urdf without running xacro: a ${...} property is left in a
     link name. -->
<robot name="xacro_name">
  <link name="${prefix}base_link">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
  </link>
</robot>
