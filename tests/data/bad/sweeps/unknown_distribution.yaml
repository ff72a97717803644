name: bad_sweep
base: ../../../../scenarios/paper_circle_kinematic.yaml
seed: 1
grid:
  physics.ground_friction: [0.5, 0.8]
monte_carlo:
  samples: 3
  parameters:
    payload.mass: {distribution: cauchy, min: 0.0, max: 1.0}
