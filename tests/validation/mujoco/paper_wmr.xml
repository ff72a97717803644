<!-- The paper robot (robots/paper_wmr/paper_wmr.urdf) as MuJoCo MJCF, for the slip-physics
     validation (mujoco_replay.cc, tools/dev/validate): the URDF's masses, inertias and joint
     layout, colliding as wmrsim's Bullet world collides it.
     Where it differs from the URDF, and why:
     - Drive wheels collide as spheres of the wheel radius (r = 0.085 m), not the URDF's
       0.04 m wide cylinders: wmrsim's default wheel contact model (a one-point contact
       under the axle, so the wheel cannot rock between its rims).
     - The ground is a plane with friction mu (this file's 0.3 is overridden by
       mujoco_replay's MU argument). Its priority makes MuJoCo use the ground's coefficient
       alone; wmrsim takes the product of the ground's mu and the robot's 1.0: both mu.
     - Coulomb sliding friction only (condim 3): no torsional or rolling friction, as wmrsim
       (rolling and spinning friction 0); restitution has no counterpart in MuJoCo's
       soft contacts, whose damping ratio 1 (solref) makes them non-bouncing.
     - Contacts are stiff but soft (solref time constant 5 ms at the 1 ms step, critically
       damped; solimp 0.95-0.99); Bullet's are rigid with position correction. At 2 ms
       (MuJoCo's floor, twice the step) sliding wheels make the robot hop (a skid-steer
       spin's chi 2.02, its yaw rate jittering 7 %); from 3 ms to 20 ms chi stays within
       3e-4 of 1 + (L/B)^2 = 1.694, as at 1 ms with a 0.2 ms step (5e-5).
     - The friction cone is elliptic (mu N in any direction) with impratio 10 (friction
       impedance 10x stiffer than the normal's, so sticking contacts do not creep): the
       Coulomb law wmrsim should obey, not Bullet's two-row approximation of it.
     - The caster fork has no collider in the URDF either; its frames, masses and inertias
       are the URDF's. Joints have no damping or friction (the URDF has no <dynamics>,
       and wmrsim ignores it: motor friction lives in its DC motor model, which the replay
       replaces by the logged wheel speeds).
     - The drive joints are named in the custom text fields drive_left and drive_right
       (wmrsim's drive_joints), which mujoco_replay reads. It imposes their speeds by giving
       them a large armature at load time (mujoco_replay.cc says why), so a drive wheel's
       spin inertia does not slow its imposed speed; it enters only the wheel's gyroscopic
       moment. Its iyy here is the paper's I_w = 0.08 kg m^2, wheel and drive train, as the
       planar model takes it. wmrsim splits it: the URDF's wheel link holds 0.072 and the
       sized motors add their reflected rotor N^2 J_r as a disc's inertia (N^2 J_r about the
       axle, half of it across), 0.0082 at mu 0.8 (robots/README.md). That share scales with
       the mu the motors are sized for: 0.0031 on the high-speed circle's 0.3, 0.0092 on the
       paper circle's 0.9. The gap to 0.08 moves the gyroscopic moment by under 0.2 N m
       (22 rad/s wheels turning at 1.5 rad/s, against the weight's ~80 N m about a wheel)
       and the yaw inertia by under 0.2 %.
     - The chassis box never touches the ground (its bottom is 0.105 m up); it is kept for
       completeness. -->
<mujoco model="paper_wmr">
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
    <!-- The drive spheres overlap the chassis box; wmrsim turns self-collision off. -->
    <exclude body1="base_link" body2="left_wheel"/>
    <exclude body1="base_link" body2="right_wheel"/>
    <exclude body1="base_link" body2="caster_fork"/>
    <exclude body1="base_link" body2="caster_wheel"/>
    <exclude body1="caster_fork" body2="caster_wheel"/>
  </contact>
</mujoco>
