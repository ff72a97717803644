# The paper's circular trajectory (section 3.2): reference speed 1 m/s and turn rate
# 1 rad/s (a 1 m radius circle), every controller parameter 1, control period 100 ms.
# The paper states no initial error; the robot starts 0.5 m outside the circle.
# Physics mode: the URDF robot in Bullet with DC motors, encoder odometry feedback.
# Guards: the improved SMC still converges on a real robot at 1 m/s.
name: paper_circle
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 20.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.25}     # measured 0.158
  final_position_error_m: {max: 0.02}   # measured 0.0008
  odometry_drift_m: {max: 0.01}         # measured 0.001
  max_lateral_velocity_mps: {max: 0.001}  # measured 2e-9: no skid at 1 m/s on mu 0.9
