# Sweep scaling benchmark (tests/bench/README.md): 60 Monte Carlo runs of the paper
# circle in physics mode, 20 s each at 1 kHz, friction and start pose drawn per run.
#   tools/wmrsim sweep tests/bench/sweep_scaling.yaml --jobs 1 --out /tmp/scaling_j1
#   tools/wmrsim sweep tests/bench/sweep_scaling.yaml --jobs 2 --out /tmp/scaling_j2
name: sweep_scaling
base: ../../scenarios/paper_circle.yaml
seed: 2024
set:
  mode: physics
  expect: {}
monte_carlo:
  samples: 60
  parameters:
    physics.ground_friction: {distribution: uniform, min: 0.4, max: 1.0}
    initial_pose.1: {distribution: normal, mean: -0.5, stddev: 0.05}
