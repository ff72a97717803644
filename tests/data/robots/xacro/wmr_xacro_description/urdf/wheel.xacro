<?xml version="1.0"?>
<!-- A drive wheel on a continuous joint, named ${prefix}${side}_wheel. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find wmr_xacro_description)/urdf/inertia.xacro"/>

  <!-- reflect: +1 on the left, -1 on the right. wheel_radius comes from the caller (^);
       the width falls back to the YAML's. -->
  <xacro:macro name="wheel" params="side reflect wheel_radius:=^ width:=^|${dims.wheel.width}
                                    mass:=${dims['wheel']['mass']} *joint_origin">
    <link name="${prefix}${side}_wheel">
      <xacro:visual_and_collision material="black">
        <origin rpy="${pi/2} 0 0"/>
        <geometry><cylinder radius="${wheel_radius}" length="${width}"/></geometry>
      </xacro:visual_and_collision>
      <inertial>
        <xacro:wheel_inertia m="${mass}" r="${wheel_radius}" h="${width}"/>
      </inertial>
    </link>
    <joint name="${prefix}${side}_wheel_joint" type="continuous">
      <parent link="${prefix}base_link"/>
      <child link="${prefix}${side}_wheel"/>
      <xacro:insert_block name="joint_origin"/>
      <axis xyz="0 1 0"/>
      <limit>
        <xacro:attribute name="effort" value="${wheel_effort}"/>
        <xacro:attribute name="velocity" value="${20.0}"/>
      </limit>
    </joint>
    <xacro:element xacro:name="gazebo" reference="${prefix}${side}_wheel">
      <mu1>${wheel_mu}</mu1>
      <mu2>${wheel_mu}</mu2>
    </xacro:element>
  </xacro:macro>
</robot>
