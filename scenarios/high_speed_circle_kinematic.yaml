# The kinematic twin of high_speed_circle.yaml: in the paper's model nothing slips,
# so the same circle at the same speed is tracked exactly. The gap between the two
# is what the physics adds.
name: high_speed_circle_kinematic
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: kinematic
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
  max_position_error_m: {max: 0.01}  # measured 0.002
