# A gentle line on a grippy floor (0.4 m/s, mu = 0.9) from a small initial error:
# nothing here should make the wheels slip, so physics and kinematics must agree.
name: grippy_line
robot: ../../../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 10.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: line, speed: 0.4, start: [0.0, 0.0, 0.0]}
initial_pose: [-0.1, -0.1, 0.05]
initial_velocity: [0.4, 0.0]
feedback: ground_truth
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 0.5, eps2: 0.5, h1: 1.0, h2: 1.0}
