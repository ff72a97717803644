# Model mismatch: the paper robot's true wheels are 2 % larger than its URDF says, while
# the controller and the encoder odometry keep the URDF's r = 0.085 m. On a 0.5 m/s line
# the odometry under-reads every metre by 2 %, so the controller, which tracks the
# odometry, drives the true robot 2 % ahead: after 5 m, 0.10 m (ros2's odometry
# calibration multipliers exist to remove this).
# Guards: the drift matches the geometry (x_true / x_odometry = 1.02).
name: wheel_radius_mismatch
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 10.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: line, speed: 0.5, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, 0.0, 0.0]
initial_velocity: [0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
uncertainty: {wheel_radius_scale: [1.02, 1.02]}
expect:
  odometry_drift_m: {min: 0.095, max: 0.105}        # geometry: 0.02 * 5.0 m = 0.100; measured 0.1001
  final_position_error_m: {min: 0.095, max: 0.105}  # the truth is where the odometry is not
