# Slip onset of the paper robot on a 1 m radius circle (physics mode): at what ground
# friction does the improved SMC lose the circle, and how does that depend on speed?
# On a circle of radius R at speed v the wheels must carry the centripetal
# acceleration v^2 / R, so pure Coulomb friction alone predicts sliding above
# v^2 / (R g) = mu: mu = 0.02 at 0.4 m/s up to 0.2 at 1.4 m/s. The robot starts on the
# circle at rest, so the start-up acceleration loads the wheels too.
# 6 frictions x 6 speeds = 36 runs of 10 s:
#   tools/wmrsim sweep scenarios/sweeps/slip_onset.yaml
#   /usr/bin/python3 tools/plots/plot_sweep.py out/slip_onset/results.csv \
#       --x physics.ground_friction --y trajectory.speed --metric max_lateral_velocity_mps
name: slip_onset
base: ../paper_circle.yaml
seed: 1
set:
  mode: physics
  duration: 10.0
  initial_pose: [0.0, 0.0, 0.0]
  expect: {}
grid:
  physics.ground_friction: [0.05, 0.1, 0.2, 0.3, 0.5, 0.8]
  # speed and turn rate together keep the radius at 1 m
  zip:
    trajectory.speed: [0.4, 0.6, 0.8, 1.0, 1.2, 1.4]
    trajectory.angular_speed: [0.4, 0.6, 0.8, 1.0, 1.2, 1.4]
