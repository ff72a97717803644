name: bad_sweep
base: ../../../../scenarios/csv_circle.yaml
seed: 1
grid:
  trajectory.file: [paths/circle_10hz.csv, paths/absent.csv]
