# scenarios/high_speed_circle.yaml, logged every physics step for tools/dev/validate: the
# paper's limits (1.5 m/s, 1.5 rad/s) on a 1 m circle on mu = 0.3, where the robot skids
# out. This run is replayed, not checked: its expect: only declares the skid (the shipped
# scenario's min on the position error), without which wmrsim calls a robot that leaves
# its path diverged (exit 3).
name: validate_high_speed_circle
robot: ../../../../robots/paper_wmr/paper_wmr.urdf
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
log: {rate: physics}
expect:
  rms_position_error_m: {min: 0.5}  # declares the skid (measured 1.94)
