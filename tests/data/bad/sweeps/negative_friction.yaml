name: bad_sweep
base: ../../../../scenarios/paper_circle_kinematic.yaml
seed: 1
grid:
  physics.ground_friction: [0.5, -1.0]
