# A sideways shove: the paper robot on its 0.5 m/s line is pushed 300 N to its left (world
# +y) for 0.2 s at its centre of mass, which is more than its wheels' friction can hold
# (mu 0.9 on the drive wheels' ~190 N of load, ~170 N): its wheels slide sideways, the
# no-side-slip constraint the law assumes is broken, and the robot must then come back to
# the line. Encoders cannot see a sideways slide, so the controller is fed the true pose here
# (as from a motion-capture or RTK fix); with odometry feedback the slide would stay
# uncorrected as odometry drift.
# Guards: the push makes it slide (lateral velocity) and the law recovers (final error).
name: lateral_push
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 20.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: line, speed: 0.5, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, 0.0, 0.0]
initial_velocity: [0.5, 0.0]
feedback: ground_truth
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
disturbances:
  - {type: force, start: 4.0, duration: 0.2, force: [0.0, 300.0, 0.0]}
expect:
  max_lateral_velocity_mps: {min: 0.2}  # measured 0.59: it slides (unpushed: 0.002)
  max_position_error_m: {min: 0.1}      # measured 0.207: knocked off the line
  final_position_error_m: {max: 0.03}   # measured 0.0066: and back on it
