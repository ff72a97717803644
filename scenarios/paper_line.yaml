# The paper's straight line (section 3.1): the robot starts at 0.4 m/s and 0.3 rad/s,
# every controller parameter 1.5, control period 100 ms. The reference runs along
# the x axis at 0.4 m/s (the paper does not print its speed: the robot's initial
# speed is taken). The paper states no initial error; the robot starts 1 m behind and
# 0.5 m to the right of the reference, heading 0.3 rad towards the line. Physics mode, encoder odometry feedback. Guards: convergence onto the
# line on the physical robot.
name: paper_line
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 30.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: line, speed: 0.4, start: [0.0, 0.0, 0.0]}
initial_pose: [-1.0, -0.5, 0.3]
initial_velocity: [0.4, 0.3]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.5, k: 1.5, eps1: 1.5, eps2: 1.5, h1: 1.5, h2: 1.5}
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.25}     # measured 0.155
  final_position_error_m: {max: 0.05}   # measured 0.026, mostly odometry drift
  odometry_drift_m: {max: 0.05}         # measured 0.025: start-up wheel slip
  max_lateral_velocity_mps: {max: 0.05}
