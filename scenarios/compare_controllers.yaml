# The controller comparison of `wmrsim compare` (README "Controller comparison"): a
# figure eight 4 m wide, one loop every 20 s (reference speed 0.31 to 0.89 m/s, turn
# rate changing sign at every crossing), the robot starting 0.5 m off the path and
# turned 0.5 rad away. Kinematic model (eq. 7) with ideal feedback, so the table
# compares the laws alone; compare_controllers_physics.yaml is its physics twin.
# The improved SMC runs with the paper's gains (all 1); the other controllers take
# the defaults of `wmrsim compare` (tools/cli/compare_command.h).
# Guards (wmrsim check): the improved SMC converges and stays on the path.
name: compare_controllers
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: kinematic
duration: 40.0
physics: {dt: 0.001}
trajectory: {type: figure_eight, half_width: 2.0, period: 20.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.5]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.13}     # measured 0.093
  final_position_error_m: {max: 0.03}   # measured 0.009
  settling_time_s: {max: 6.0}           # measured 3.9
  control_total_variation: {max: 35.0}  # measured 21.8 (classic_smc's sgn: 1429)
