<!-- The paper robot with its caster fixed (tests/data/robots/paper_wmr_ideal_caster.urdf)
     as MuJoCo MJCF, for tools/dev/validate's high_speed_circle_ideal_caster case: paper_wmr.xml
     (whose comment says how it differs from its URDF, and why) with the caster's swivel
     and wheel joints welded, the same masses, inertias and places, so that its ball of
     radius 0.04 m touches the ground at (0.32, 0), the trailing position, as an ideal
     frictionless ball caster: wmrsim makes a caster fixed to the chassis frictionless, and
     the planar model assumes one there.
     - Frictionless: condim 1 (a normal force only) and friction 0 on the ball, with a
       priority (2) above the ground's (1). MuJoCo takes a contact's condim, friction,
       solref and solimp from the geom of higher priority alone (the ground's mu, which
       mujoco_replay sets, never reaches this pair); at equal priority it would take the
       larger condim and friction, the default's 3 and 1.0. condim 1 is needed as well as
       friction 0: MuJoCo raises a contact's friction to at least mjMINMU = 1e-5. The ball
       keeps the default's solref and solimp, the ground's. -->
<mujoco model="paper_wmr_ideal_caster">
  <option timestep="0.001" gravity="0 0 -9.81" cone="elliptic" impratio="10" solver="Newton"
          iterations="100" tolerance="1e-10"/>
  <custom>
    <text name="drive_left" data="left_wheel_joint"/>
    <text name="drive_right" data="right_wheel_joint"/>
  </custom>
  <default>
    <geom condim="3" friction="1 0 0" solref="0.005 1" solimp="0.95 0.99 0.001"/>
  </default>
  <worldbody>
    <geom name="ground" type="plane" size="0 0 1" friction="0.3 0 0" priority="1"/>
    <body name="base_link" pos="0 0 0.085">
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
        <inertial pos="-0.015 0 -0.02" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
        <body name="caster_wheel" pos="-0.03 0 -0.045">
          <inertial pos="0 0 0" mass="0.2" diaginertia="0.000095 0.00016 0.000095"/>
          <geom name="caster_ball" type="sphere" size="0.04" condim="1" friction="0 0 0"
                priority="2"/>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <!-- The drive spheres overlap the chassis box; wmrsim turns self-collision off. The
         welded caster bodies share base_link's weld, whose geoms MuJoCo never collides. -->
    <exclude body1="base_link" body2="left_wheel"/>
    <exclude body1="base_link" body2="right_wheel"/>
  </contact>
</mujoco>
