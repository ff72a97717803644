# A straight line at 0.8 m/s across a 1 m strip of ice (mu = 0.05) on a grippy floor
# (mu = 0.9), with the robot starting 0.3 m off the line so that it is still
# correcting when it reaches the ice. On the ice the wheels cannot transmit the
# commanded forces; encoder odometry counts wheel turns that did not move the robot.
# Guards: the robot crosses the patch and recovers the line afterwards; the slip is
# visible in the metrics.
name: ice_patch
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 15.0
physics:
  dt: 0.001
  ground_friction: 0.9
  friction_patches:
    - {x: [2.0, 3.0], y: [-2.0, 2.0], friction: 0.05}
trajectory: {type: line, speed: 0.8, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.3, 0.0]
initial_velocity: [0.8, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.5, k: 1.5, eps1: 1.5, eps2: 1.5, h1: 1.5, h2: 1.5}
expect:
  final_position_error_m: {max: 0.3}   # measured 0.258, nearly all odometry drift
  max_slip_ratio: {min: 0.2}           # measured 0.64 on the ice
