# Up a 10 degree slope: the paper robot follows a 0.5 m/s line (in the ground plane's
# projection) straight up a plane rising towards +x. Its wheels must lift it: the summed
# steady wheel torque exceeds the level ground's by m g sin(a) r = 34 * 9.81 * 0.1736 *
# 0.085 = 4.92 N m (log.csv torque_l + torque_r: measured 4.92). The encoders measure
# distance along the incline, 1 / cos(a) times its projection, so when the odometry has
# covered the reference's 5 m the truth's projection has covered 5 cos(a): it lags by
# 5 m (1 - cos a) = 0.076 m.
# Guards: the climb's odometry error matches the geometry; the robot stays upright.
name: slope_climb
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 10.0
physics: {dt: 0.001, ground_friction: 0.9}
terrain: {type: slope, angle: 0.1745, uphill: 0.0}
trajectory: {type: line, speed: 0.5, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, 0.0, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
expect:
  odometry_drift_m: {min: 0.070, max: 0.082}  # geometry: 5 m (1 - cos a) = 0.076; measured 0.0758
  final_position_error_m: {max: 0.1}          # measured 0.0758, all of it the odometry's
  max_lateral_velocity_mps: {max: 0.01}       # measured 4e-14: no skid
