# The paper's circle (1 m/s, 1 rad/s) over an unreliable link: every command reaches the
# wheel drivers one control period (100 ms) late, and one in ten is lost (seeded), the
# drivers holding the last one that arrived, as the paper's communication interruptions
# would. Otherwise paper_circle.yaml (physics, odometry feedback, 0.5 m start offset).
# Guards: the improved SMC still converges with a one-period delay and 10 % loss.
name: delayed_commands
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 20.0
seed: 7
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
communication: {delay: 0.1, drop_probability: 0.1}
expect:
  rms_position_error_m: {max: 0.23}     # measured 0.183 (no delay or loss: 0.158)
  final_position_error_m: {max: 0.01}   # measured 0.0046
  max_position_error_m: {max: 0.8}      # measured 0.671 (the delay swings it out first)
