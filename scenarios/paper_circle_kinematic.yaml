# The paper's circular trajectory (section 3.2): reference speed 1 m/s and turn rate
# 1 rad/s (a 1 m radius circle), every controller parameter 1, control period 100 ms.
# The paper states no initial error; the robot starts 0.5 m outside the circle.
# The kinematic twin of paper_circle.yaml: the paper's own model (eq. 7) with ideal
# pose feedback. Guards: the law as printed converges onto the circle.
name: paper_circle_kinematic
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: kinematic
duration: 20.0
physics: {dt: 0.001}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.15}     # measured 0.104
  final_position_error_m: {max: 0.01}   # measured 0.0007
  settling_time_s: {max: 4.0}           # measured 2.5
