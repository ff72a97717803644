# The physics twin of compare_controllers.yaml: the same figure eight, start and
# gains on the Bullet plant (DC motors, wheel-ground friction 0.9) with encoder
# odometry as feedback, so the table shows what slip, motor dynamics and odometry
# drift do to each law: `wmrsim compare scenarios/compare_controllers_physics.yaml`.
# Guards (wmrsim check): the improved SMC converges and stays on the path.
name: compare_controllers_physics
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 40.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: figure_eight, half_width: 2.0, period: 20.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.5]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.17}     # measured 0.117
  final_position_error_m: {max: 0.03}   # measured 0.0034
  settling_time_s: {max: 6.5}           # measured 4.4
  control_total_variation: {max: 35.0}  # measured 22.0
