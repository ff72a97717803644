name: bad_sweep
base: ../../../../scenarios/paper_circle_kinematic.yaml
seed: 1
monte_carlo:
  samples: 2000000
  parameters:
    duration: {distribution: uniform, min: 1.0, max: 2.0}
