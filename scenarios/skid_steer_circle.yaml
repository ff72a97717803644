# A 15 kg four-wheel skid-steer robot (robots/skid_steer: wheelbase L = 0.30 m, track
# B = 0.36 m, 0.5 m long) on a circle of twice its length (1 m across) at 0.3 m/s: every
# joint of a side is driven with that side's set-point, each by its own motor (sized from
# the robot). The wheels must skid sideways to turn, so the turn rate is below
# r (w_R - w_L) / B: under Coulomb friction with even load a skid steer turns as a
# differential drive of track (1 + (L/B)^2) B = 1.694 * 0.36 = 0.61 m would, and the
# controller and the odometry use that effective track (track_width, the role of ros2
# diff_drive_controller's wheel_separation_multiplier, here 1.69). It tracks best at that
# closed-form value: 0.60 or 0.62 m leave 0.10-0.11 m of odometry drift after 20 s.
# Guards: skid-steer drive works end to end with odometry feedback, within a few cm.
name: skid_steer_circle
robot: ../robots/skid_steer/urdf/skid_steer.urdf
package_paths: [../robots]
drive_joints:
  left: [front_left_wheel_joint, rear_left_wheel_joint]
  right: [front_right_wheel_joint, rear_right_wheel_joint]
track_width: 0.61
mode: physics
duration: 20.0
physics: {dt: 0.001}
trajectory: {type: circle, speed: 0.3, angular_speed: 0.6, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.1, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.0, w: 1.5}
expect:
  rms_position_error_m: {max: 0.07}        # measured 0.044 (0.1 m initial offset included)
  final_position_error_m: {max: 0.04}      # measured 0.012
  odometry_drift_m: {max: 0.04}            # measured 0.012: skidding wheels mislead odometry
