<!-- The four-wheel skid steer (robots/skid_steer/urdf/skid_steer.urdf) as MuJoCo MJCF, for
     the slip-physics validation (mujoco_replay.cc, tools/dev/validate): the URDF's masses,
     inertias and joint layout (wheelbase L = 0.30 m, track B = 0.36 m, r = 0.1 m),
     colliding as wmrsim's Bullet world collides it.
     Where it differs from the URDF, and why:
     - Wheels collide as spheres of the wheel radius, not the URDF's 0.06 m wide cylinders:
       wmrsim's default wheel contact model.
     - The body collides as a 0.5 x 0.3 x 0.15 m box, the convex hull wmrsim makes of
       meshes/body.stl (whose bounds are exactly that box); it never touches the ground
       (its bottom is 0.055 m up).
     - No visual meshes and no package:// paths: MuJoCo needs neither for contact.
     - The URDF's <limit effort velocity> are not modelled: the replay imposes the logged
       wheel speeds, which wmrsim's motors already kept within them.
     - The ground is a plane with friction mu (this file's 0.8, wmrsim's default
       ground_friction, is overridden by mujoco_replay's MU argument). Its priority makes
       MuJoCo use the ground's coefficient alone; wmrsim takes the product of the ground's
       mu and the robot's 1.0: both mu.
     - Coulomb sliding friction only (condim 3): no torsional or rolling friction, as wmrsim.
     - Contacts are stiff but soft (solref time constant 5 ms at the 1 ms step, critically
       damped; solimp 0.95-0.99); Bullet's are rigid with position correction. At 2 ms
       (MuJoCo's floor, twice the step) sliding wheels make the robot hop (a skid-steer
       spin's chi 2.02, its yaw rate jittering 7 %); from 3 ms to 20 ms chi stays within
       3e-4 of 1 + (L/B)^2 = 1.694, as at 1 ms with a 0.2 ms step (5e-5).
     - Elliptic friction cone with impratio 10: the Coulomb law wmrsim should obey, not
       Bullet's two-row approximation of it.
     - The drive joints are named in the custom text fields drive_left and drive_right
       (the scenario's drive_joints), which mujoco_replay reads and imposes speeds on
       through a large armature it adds at load time. Both joints of a side get that side's
       logged speed (wmrsim logs the mean of a side; each wheel has its own motor there).
       The wheels' iyy is the URDF's 0.004 kg m^2: wmrsim adds its sized motors' reflected
       rotor inertia (N^2 J_r = 0.0032 kg m^2 on mu 0.8), which the imposed speeds make
       irrelevant but for the gyroscopic moment, and on a spin on the spot the two sides'
       opposite spins cancel that. -->
<mujoco model="skid_steer">
  <option timestep="0.001" gravity="0 0 -9.81" cone="elliptic" impratio="10" solver="Newton"
          iterations="100" tolerance="1e-10"/>
  <custom>
    <text name="drive_left" data="front_left_wheel_joint rear_left_wheel_joint"/>
    <text name="drive_right" data="front_right_wheel_joint rear_right_wheel_joint"/>
  </custom>
  <default>
    <geom condim="3" friction="1 0 0" solref="0.005 1" solimp="0.95 0.99 0.001"/>
    <default class="wheel">
      <geom type="sphere" size="0.1"/>
    </default>
  </default>
  <worldbody>
    <geom name="ground" type="plane" size="0 0 1" friction="0.8 0 0" priority="1"/>
    <body name="base_link" pos="0 0 0.13">
      <freejoint/>
      <inertial pos="0 0 0" mass="12.0" diaginertia="0.1125 0.2725 0.34"/>
      <geom name="body" type="box" size="0.25 0.15 0.075"/>
      <body name="front_left_wheel" pos="0.15 0.18 -0.03">
        <joint name="front_left_wheel_joint" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.00224 0.004 0.00224"/>
        <geom name="front_left_tyre" class="wheel"/>
      </body>
      <body name="rear_left_wheel" pos="-0.15 0.18 -0.03">
        <joint name="rear_left_wheel_joint" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.00224 0.004 0.00224"/>
        <geom name="rear_left_tyre" class="wheel"/>
      </body>
      <body name="front_right_wheel" pos="0.15 -0.18 -0.03">
        <joint name="front_right_wheel_joint" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.00224 0.004 0.00224"/>
        <geom name="front_right_tyre" class="wheel"/>
      </body>
      <body name="rear_right_wheel" pos="-0.15 -0.18 -0.03">
        <joint name="rear_right_wheel_joint" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.00224 0.004 0.00224"/>
        <geom name="rear_right_tyre" class="wheel"/>
      </body>
    </body>
  </worldbody>
  <contact>
    <!-- The wheel spheres overlap the body box; wmrsim turns self-collision off. -->
    <exclude body1="base_link" body2="front_left_wheel"/>
    <exclude body1="base_link" body2="rear_left_wheel"/>
    <exclude body1="base_link" body2="front_right_wheel"/>
    <exclude body1="base_link" body2="rear_right_wheel"/>
  </contact>
</mujoco>
