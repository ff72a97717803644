# scenarios/paper_circle.yaml, logged every physics step for tools/dev/validate: the paper's
# 1 m circle at 1 m/s on mu = 0.9, where the wheels should barely slip. Its expect:
# thresholds are left out: this run is replayed, not checked.
name: validate_paper_circle
robot: ../../../../robots/paper_wmr/paper_wmr.urdf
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
log: {rate: physics}
