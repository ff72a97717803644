<!-- The paper robot (robots/paper_wmr/paper_wmr.urdf) as MuJoCo MJCF, for the startup
     and stepping benchmarks only (tests/bench/README.md): the same masses, inertias and
     joint layout, contact shapes as wmrsim's Bullet world collides them (drive wheels as
     spheres of the wheel radius, a ball caster wheel on a swivel, the chassis box), the
     ground's mu 0.9 of scenarios/paper_circle.yaml, 1 kHz Euler steps and a
     velocity servo on each drive wheel holding the 1 m circle's wheel speeds. -->
<mujoco model="paper_wmr">
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default>
    <geom condim="3" friction="0.9 0.005 0.0001"/>
  </default>
  <worldbody>
    <geom name="ground" type="plane" size="0 0 1" friction="0.9 0.005 0.0001"/>
    <body name="base_link" pos="0 -0.5 0.085">
      <freejoint/>
      <inertial pos="0.15578 0 0.1" mass="29.5" diaginertia="1.2 2.39 3.14536"/>
      <geom name="chassis" type="box" pos="0.12 0 0.12" size="0.35 0.22 0.10"/>
      <body name="left_wheel" pos="0 0.252 0">
        <joint name="left_wheel_joint" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="2.0" diaginertia="0.36 0.08 0.36"/>
        <geom name="left_tyre" type="sphere" size="0.085"/>
      </body>
      <body name="right_wheel" pos="0 -0.252 0">
        <joint name="right_wheel_joint" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="2.0" diaginertia="0.36 0.08 0.36"/>
        <geom name="right_tyre" type="sphere" size="0.085"/>
      </body>
      <body name="caster_fork" pos="0.35 0 0">
        <joint name="caster_swivel_joint" type="hinge" axis="0 0 1"/>
        <inertial pos="-0.015 0 -0.02" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
        <body name="caster_wheel" pos="-0.03 0 -0.045">
          <joint name="caster_wheel_joint" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="0.2" diaginertia="0.000095 0.00016 0.000095"/>
          <geom name="caster_ball" type="sphere" size="0.04"/>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <exclude body1="base_link" body2="left_wheel"/>
    <exclude body1="base_link" body2="right_wheel"/>
    <exclude body1="base_link" body2="caster_fork"/>
    <exclude body1="caster_fork" body2="caster_wheel"/>
  </contact>
  <actuator>
    <!-- Wheel speeds of v = 1 m/s, w = 1 rad/s: (v -+ w b / 2) / r, b = 0.504 m, r = 0.085 m. -->
    <velocity name="left_drive" joint="left_wheel_joint" kv="60"/>
    <velocity name="right_drive" joint="right_wheel_joint" kv="60"/>
  </actuator>
</mujoco>
