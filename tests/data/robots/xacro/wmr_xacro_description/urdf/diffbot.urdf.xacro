<?xml version="1.0"?>
<!-- The xacro test robot: a box chassis, two drive wheels, a ball caster (or, with
     use_caster:=false, a skid). diffbot_expanded.urdf is what xacro makes of it with the
     default args. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="wmr_xacro_diffbot">
  <xacro:arg name="prefix" default=""/>
  <xacro:arg name="use_caster" default="true"/>
  <xacro:arg name="payload_mass" default="0.0"/>

  <xacro:property name="dims"
      value="${load_yaml('$(find wmr_xacro_description)/config/dimensions.yaml')}"/>
  <xacro:property name="prefix" value="$(arg prefix)"/>
  <xacro:property name="wheel_radius" value="${dims['wheel']['radius']}"/>
  <xacro:property name="track_width" value="${dims.wheel_separation}"/>
  <xacro:property name="wheel_effort" value="5.0"/>
  <xacro:property name="wheel_mu" value="1.0"/>
  <xacro:property name="chassis" value="${dims.chassis}"/>

  <xacro:include filename="wheel.xacro"/>

  <link name="${prefix}base_link">
    <xacro:visual_and_collision>
      <origin xyz="0 0 0"/>
      <geometry><box size="${chassis.length} ${chassis.width} ${chassis.height}"/></geometry>
    </xacro:visual_and_collision>
    <inertial>
      <xacro:box_inertia m="${chassis.mass + float('$(arg payload_mass)')}"
                         x="${chassis.length}" y="${chassis.width}" z="${chassis.height}"/>
    </inertial>
  </link>

  <xacro:wheel side="left" reflect="1">
    <origin xyz="0 ${track_width / 2} 0"/>
  </xacro:wheel>
  <xacro:wheel side="right" reflect="-1">
    <origin xyz="0 ${-track_width / 2} 0"/>
  </xacro:wheel>

  <!-- The caster's ball touches the ground under the axle: its centre is
       wheel_radius - caster radius below the joint plane. -->
  <xacro:property name="caster" value="${dims.caster}"/>
  <xacro:if value="$(arg use_caster)">
    <link name="${prefix}caster">
      <xacro:visual_and_collision>
        <origin xyz="0 0 0"/>
        <geometry><sphere radius="${caster.radius}"/></geometry>
      </xacro:visual_and_collision>
      <inertial><xacro:sphere_inertia m="${caster.mass}" r="${caster.radius}"/></inertial>
    </link>
  </xacro:if>
  <xacro:unless value="$(arg use_caster)">
    <link name="${prefix}skid">
      <collision><geometry><box size="0.02 0.02 ${2 * caster.radius}"/></geometry></collision>
      <inertial><xacro:box_inertia m="${caster.mass}" x="0.02" y="0.02" z="${2 * caster.radius}"/></inertial>
    </link>
  </xacro:unless>
  <xacro:property name="support" value="${'caster' if '$(arg use_caster)' == 'true' else 'skid'}"/>
  <joint name="${prefix}${support}_joint" type="fixed">
    <parent link="${prefix}base_link"/>
    <child link="${prefix}${support}"/>
    <origin xyz="${caster.offset_x} 0 ${caster.radius - wheel_radius}"/>
  </joint>
</robot>
