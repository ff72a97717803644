# Bring your own path: a 2 m square with chamfered corners given as waypoints, driven
# at a constant 0.5 m/s along the natural cubic spline through them. The spline rounds
# each chamfer (turn rate up to 0.95 rad/s) and bends the other way on the way to the
# middle of the next side (down to -0.44 rad/s): it passes through every point and
# bends least, it does not keep straight lines straight. Physics mode, encoder
# odometry feedback, the robot 0.3 m right of the first point. Guards: a path given as
# waypoints is tracked as tightly as the built-in shapes.
name: waypoints_square
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 13.5
physics: {dt: 0.001, ground_friction: 0.9}
trajectory:
  type: waypoints
  speed: 0.5
  points: [[1, 0], [1.5, 0], [2, 0.5], [2, 1], [2, 1.5], [1.5, 2], [1, 2], [0.5, 2], [0, 1.5],
           [0, 1], [0, 0.5], [0.5, 0], [1, 0]]
initial_pose: [1.0, -0.3, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
feedback: odometry
expect:
  rms_position_error_m: {max: 0.12}      # measured 0.097
  final_position_error_m: {max: 0.0022}  # measured 0.0014
  settling_time_s: {max: 4.0}            # measured 3.3
  odometry_drift_m: {max: 0.0027}        # measured 0.0017
