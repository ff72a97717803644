# The paper's circle with a 15 kg payload 0.25 m ahead of the axle and 0.2 m up:
# total mass 49 kg and the COM moves forward to about 0.17 m (the paper warns that
# payloads change mass, inertia and COM). The controller is the same; the motors have
# to work harder and the caster carries more of the load.
# Guards: the unchanged controller still converges with the heavier, front-loaded
# robot.
name: payload
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 20.0
physics: {dt: 0.001, ground_friction: 0.9}
payload: {mass: 15.0, position: [0.25, 0.0, 0.2], inertia: [0.2, 0.2, 0.2]}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
expect:
  rms_position_error_m: {max: 0.3}     # measured 0.147
  final_position_error_m: {max: 0.05}  # measured 0.0035
