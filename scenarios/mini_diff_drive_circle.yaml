# A 1 kg, 0.2 m differential-drive robot (robots/mini_diff_drive, a ROS-style package:
# massless base_footprint, package:// STL meshes, a mesh collision chassis, a ball caster
# on a fixed joint) on a 0.5 m circle at 0.3 m/s. No motors: block, so the motors are
# sized from the robot (sim/drive/motor_sizing.h); the package is found through
# package_paths (ROS_PACKAGE_PATH works the same). Odometry feedback.
# Guards: a light robot with 2e-5 kg m^2 wheels at dt 1 ms keeps a stable motor loop and
# tracks within centimetres; its ball caster does not drag (frictionless fixed caster).
name: mini_diff_drive_circle
robot: ../robots/mini_diff_drive/urdf/mini_diff_drive.urdf
package_paths: [../robots]
drive_joints: {left: wheel_left_joint, right: wheel_right_joint}
mode: physics
duration: 20.0
physics: {dt: 0.001}
trajectory: {type: circle, speed: 0.3, angular_speed: 0.6, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.1, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 0.5, w: 2.0}
render: {camera: follow}
expect:
  rms_position_error_m: {max: 0.045}       # measured 0.0390 (0.1 m initial offset included)
  final_position_error_m: {max: 0.02}      # measured 0.0055
  odometry_drift_m: {max: 0.008}           # measured 0.0056
  # measured 8.6e-4 (at the launch; 4.7e-4 on the circle): no skid. The chassis pitches back
  # 0.023 rad on its sprung caster, which puts the tracked point (the ground under the axle,
  # fixed to the chassis) r sin(pitch) = 0.76 mm off the wheels' contact line: w x 0.76 mm.
  max_lateral_velocity_mps: {max: 0.002}
