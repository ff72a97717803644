# A 15 kg four-wheel skid-steer robot (robots/skid_steer) on a 3 m circle at 0.3 m/s:
# every joint of a side is driven with that side's set-point, each by its own motor
# (sized from the robot). The wheels must skid sideways to turn, so the turn rate is well
# below r (w_R - w_L) / b for the geometric track b = 0.44 m: the controller and the
# odometry use the effective track instead (track_width, the role of ros2
# diff_drive_controller's wheel_separation_multiplier), here 2.8 m, measured as the one
# that tracks this path best. Bullet's friction is a pyramid (mu N along and across the
# robot separately, not a cone), which resists the sideways skid more than a real tyre
# does, so this effective track is larger than a real robot's (1.5-2 b).
# Guards: skid-steer drive works end to end with odometry feedback.
name: skid_steer_circle
robot: ../robots/skid_steer/urdf/skid_steer.urdf
package_paths: [../robots]
drive_joints:
  left: [front_left_wheel_joint, rear_left_wheel_joint]
  right: [front_right_wheel_joint, rear_right_wheel_joint]
track_width: 2.8
mode: physics
duration: 20.0
physics: {dt: 0.001}
trajectory: {type: circle, speed: 0.3, angular_speed: 0.1, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.2, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.0, w: 1.5}
expect:
  rms_position_error_m: {max: 0.14}        # measured 0.092 (0.2 m initial offset included)
  final_position_error_m: {max: 0.1}       # measured 0.037
  odometry_drift_m: {max: 0.07}            # measured 0.045: skidding wheels mislead odometry
