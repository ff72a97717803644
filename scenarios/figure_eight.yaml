# A figure eight (Gerono lemniscate) 4 m wide, one loop every 20 s: the reference
# speed varies (0.31 to 0.89 m/s) and its turn rate changes sign at every crossing,
# so u_r' and w_r are never constant. Physics mode with encoder odometry.
# Guards: the law tracks a reference with varying speed and curvature.
name: figure_eight
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 40.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: figure_eight, half_width: 2.0, period: 20.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.3, 0.5]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
expect:
  rms_position_error_m: {max: 0.15}    # measured 0.078
  final_position_error_m: {max: 0.03}  # measured 0.0066
