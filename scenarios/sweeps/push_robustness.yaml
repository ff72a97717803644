# Robustness study: how hard a sideways push can the three laws take? The paper robot on
# its 0.5 m/s line (../lateral_push.yaml: true-pose feedback) is pushed sideways for 0.2 s
# with 0 to 800 N, starting at a random time between 3 and 5 s (4 draws per law and
# force); a run succeeds when it ends within 5 cm of the reference without diverging.
# 3 laws x 5 forces x 4 draws = 60 runs of 12 s:
#   tools/wmrsim sweep scenarios/sweeps/push_robustness.yaml
#   /usr/bin/python3 tools/plots/robustness_table.py out/push_robustness/results.csv \
#       --level disturbances.0.force.1 --tolerance 0.05
# prints the success rate and RMS error per law and force, and plots the success rate
# against the force (out/push_robustness/plots/success_rate.png). Add a plugin law as one
# more entry of the zip (controller.type: plugin, with its library and parameters).
name: push_robustness
base: ../lateral_push.yaml
seed: 3
set:
  expect: {}
grid:
  zip:
    controller.type: [improved_smc, classic_smc, kanayama]
    controller.gains:
      - {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
      - {eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0, boundary_layer: 0.05}
      - {kx: 1.0, ky: 1.0, ktheta: 2.0}
  disturbances.0.force.1: [0.0, 200.0, 400.0, 600.0, 800.0]
monte_carlo:
  samples: 4
  parameters:
    disturbances.0.start: {distribution: uniform, min: 3.0, max: 5.0}
