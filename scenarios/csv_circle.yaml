# Bring your own path: the paper's circle (1 m/s, 1 rad/s, radius 1 m) as samples in a
# CSV file (t,x,y,theta at 10 Hz, written by tools/dev/make_circle_csv.py), joined by a
# cubic spline. Otherwise paper_circle.yaml: physics mode, encoder odometry feedback,
# the robot 0.5 m outside the circle. Guards: a path read from a file tracks like the
# analytic one (tests/sim/execution compares the two).
name: csv_circle
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 20.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: csv, file: paths/circle_10hz.csv}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
feedback: odometry
expect:
  rms_position_error_m: {max: 0.22}        # measured 0.158 (paper_circle: 0.158)
  final_position_error_m: {max: 0.004}     # measured 0.0006
  odometry_drift_m: {max: 0.002}           # measured 0.0014
  max_lateral_velocity_mps: {max: 0.001}   # measured 2e-9: it rolls without lateral slip
