# A first scenario of your own: copy this file, change what you need, run it with
#   tools/wmrsim run my_scenario.yaml
# Only the keys below are required; every other key (scenarios/REFERENCE.md lists them all,
# with their defaults) is optional. Paths are relative to this file.
name: first_scenario            # names the output folder: out/first_scenario/
robot: ../../robots/paper_wmr/paper_wmr.urdf   # a URDF or xacro file (robots/README.md)
duration: 20.0                  # [s] simulated
physics: {dt: 0.001}            # [s] physics step; ground_friction defaults to 0.8
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0}  # or line, figure_eight, waypoints, csv
initial_pose: [0.0, -0.5, 0.0]  # [x m, y m, heading rad]: 0.5 m outside the circle
controller:
  type: improved_smc            # or classic_smc, kanayama, plugin
  period: 0.1                   # [s] the paper's 100 ms; a multiple of physics.dt
  # gains: {c: 1.0, ...}        # optional: each gain left out takes the law's default
# Optional, often wanted:
# mode: physics                 # the default: the URDF robot in Bullet, encoder odometry
# expect:                       # thresholds `wmrsim check` applies (exit 1 on a miss)
#   rms_position_error_m: {max: 0.25}
