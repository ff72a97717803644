name: bad_sweep
base: ../../../../scenarios/paper_circle_kinematic.yaml
seed: 1
grid:
  zip:
    trajectory.speed: [0.4, 0.6]
    trajectory.angular_speed: [0.4]
