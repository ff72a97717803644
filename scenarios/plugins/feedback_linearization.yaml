# A law brought as a C++ plugin (tools/examples/README.md): the example in
# tools/examples/feedback_linearization_plugin (input-output linearisation about a point
# 0.3 m ahead of the axle), on the physics figure eight of compare_controllers_physics.yaml
# (robot 0.5 m off the path and turned 0.5 rad; encoder odometry in the loop).
# Needs the plugin built first, into build/examples/feedback_linearization (the commands in
# tools/examples/README.md; tools/dev/plugin_example builds it against an installed wmrsim
# and checks this file). It lives in a sub-folder so that `wmrsim check scenarios/`
# does not need the plugin.
# Guards: the plugin loads from an install, runs in the loop and tracks the path
# (gain 1 /s and offset 0.3 m were the best of a 4 x 4 sweep of gain 0.5-3 and offset
# 0.1-0.5 on this scenario; larger gains tracked worse on the physics plant).
name: feedback_linearization
robot: ../../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 40.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: figure_eight, half_width: 2.0, period: 20.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.5]
controller:
  type: plugin
  library: ../../build/examples/feedback_linearization/libfeedback_linearization.so
  period: 0.1
  parameters: {gain: 1.0, offset: 0.3}
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.13}     # measured 0.101
  final_position_error_m: {max: 0.01}   # measured 0.0078
  settling_time_s: {max: 4.0}           # measured 3.2
  control_total_variation: {max: 27.0}  # measured 21.7
