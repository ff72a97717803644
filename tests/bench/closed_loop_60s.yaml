# Stepping benchmark (tools/dev/bench stepping): 60 s of scenarios/paper_circle.yaml in
# physics mode, 60,000 steps at 1 kHz with motors, drivers, encoders, odometry, the
# improved SMC and the log, as a whole `wmrsim run` process. Compared with MuJoCo
# loading paper_wmr.xml and taking 60,000 steps (mujoco_steps).
name: closed_loop_60s
robot: ../../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 60.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
