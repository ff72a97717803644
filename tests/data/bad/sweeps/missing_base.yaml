name: bad_sweep
base: nowhere.yaml
grid:
  duration: [1.0]
