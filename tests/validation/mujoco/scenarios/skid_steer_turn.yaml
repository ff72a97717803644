# A skid-steer turn on the spot for tools/dev/validate, logged every physics step: the
# four-wheel skid steer (robots/skid_steer, L = 0.30 m, B = 0.36 m, r = 0.1 m) with
# constant wheel set-points -+ w_cmd (B / 2) / r = -+1.8 rad/s. Kanayama's law with zero
# gains is open loop: it sends the reference's (v_r cos e_theta, w_r) = (~0, 1 rad/s)
# whatever the robot does. Under Coulomb friction with even load it then turns at
# r (w_r - w_l) / (B chi) with chi = 1 + (L/B)^2 = 1.694: 0.590 rad/s.
name: validate_skid_steer_turn
robot: ../../../../robots/skid_steer/urdf/skid_steer.urdf
package_paths: [../../../../robots]
drive_joints:
  left: [front_left_wheel_joint, rear_left_wheel_joint]
  right: [front_right_wheel_joint, rear_right_wheel_joint]
mode: physics
duration: 10.0
physics: {dt: 0.001, ground_friction: 0.8}
trajectory: {type: circle, speed: 0.001, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, 0.0, 0.0]
feedback: ground_truth
controller:
  type: kanayama
  period: 0.1
  gains: {kx: 0.0, ky: 0.0, ktheta: 0.0}
log: {rate: physics}
