# Skid: the paper's limits (1.5 m/s, 1.5 rad/s) on a 1 m circle on a slippery floor
# (mu = 0.3). The centripetal demand v^2 / R = 2.25 m/s^2 is above what the drive
# wheels can hold (about 1.4 m/s^2 at mu = 0.3 on R = 1 m, see the skid-onset test),
# so the robot slides out and the no-side-slip constraint (eq. 5) is broken.
# Guards: the physics shows the skid (lateral velocity, tracking error far above the
# grippy runs) and the run neither diverges nor hangs.
name: high_speed_circle
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 12.0
physics: {dt: 0.001, ground_friction: 0.3}
trajectory: {type: circle, speed: 1.5, angular_speed: 1.5, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, 0.0, 0.0]
initial_velocity: [1.5, 1.5]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
expect:
  max_lateral_velocity_mps: {min: 0.15}  # measured 0.234 (kinematic twin: 0)
  rms_position_error_m: {min: 0.5}       # measured 1.94 (kinematic twin: 0.002)
