name: bad_sweep
base: ../../../../scenarios/paper_circle_kinematic.yaml
seed: 1
grid:
  controller.gains.h9: [1.0, 2.0]
