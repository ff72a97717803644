# A law brought as a Python class (tools/python/README.md): Kanayama's law written in
# laws/kanayama_law.py, on the figure eight of compare_controllers.yaml (4 m wide, one
# loop every 20 s, the robot 0.5 m off the path and turned 0.5 rad). Kinematic model
# with ideal feedback, as there.
# Guards: `wmrsim` embeds Python for this scenario alone, the class gets its keyword
# parameters, and the law tracks the path; it computes the built-in kanayama, whose run
# it reproduces exactly (tests/tools/python_law_command_test.cc).
name: python_kanayama
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: kinematic
duration: 40.0
physics: {dt: 0.001}
trajectory: {type: figure_eight, half_width: 2.0, period: 20.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.5]
controller:
  type: python
  period: 0.1
  module: laws/kanayama_law.py   # a .py file, relative to the scenario file
  class: Kanayama                # any callable whose objects have update(reference, pose)
  parameters: {kx: 1.0, ky: 1.0, ktheta: 2.0}  # keyword arguments (floats), optional
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.13}     # measured 0.102
  final_position_error_m: {max: 0.03}   # measured 0.013
  settling_time_s: {max: 6.0}           # measured 4.1
  control_total_variation: {max: 27.0}  # measured 20.8
