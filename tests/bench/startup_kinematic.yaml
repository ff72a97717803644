# Start-up benchmark (tools/dev/bench startup): 0.1 s of the paper circle on the kinematic
# model, 100 steps at 1 kHz, a whole `wmrsim run` process: load the scenario and URDF,
# step, write log.csv and summary.json. Compared with MuJoCo loading paper_wmr.xml and
# taking 100 steps (mujoco_steps).
name: startup_kinematic
robot: ../../robots/paper_wmr/paper_wmr.urdf
mode: kinematic
duration: 0.1
physics: {dt: 0.001}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
