name: bad
robot: ../../../robots/paper_wmr/paper_wmr.urdf
mode: kinematic
duration: 5.0
physics:
  dt: 0.001
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: python
  period: 0.1
  module: ../python_laws/laws.py
