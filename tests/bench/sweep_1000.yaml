# Sweep throughput benchmark (tests/bench/README.md): 1000 Monte Carlo runs of the paper
# circle in physics mode, 20 s each at 1 kHz, friction and start pose drawn per run.
#   time tools/wmrsim sweep tests/bench/sweep_1000.yaml --jobs 2 --out /tmp/sweep_1000
name: sweep_1000
base: ../../scenarios/paper_circle.yaml
seed: 2024
set:
  mode: physics
  expect: {}
monte_carlo:
  samples: 1000
  parameters:
    physics.ground_friction: {distribution: uniform, min: 0.4, max: 1.0}
    initial_pose.1: {distribution: normal, mean: -0.5, stddev: 0.05}
