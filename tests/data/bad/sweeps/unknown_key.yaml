name: bad_sweep
base: ../../../../scenarios/paper_circle_kinematic.yaml
seed: 1
gird:
  duration: [1.0]
