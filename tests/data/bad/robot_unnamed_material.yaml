name: bad
robot: robots/unnamed_material.urdf
mode: kinematic
duration: 5.0
physics:
  dt: 0.001
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
