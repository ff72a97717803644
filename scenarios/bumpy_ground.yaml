# Bumpy ground: the paper robot on its 1 m circle at 0.5 m/s over a field of 5 cm bumps
# (scenarios/terrain/bumps.png, written by tools/dev/make_terrain_heightmap.py: 1.6 m apart,
# level within 2 m of the origin). The wheels ride over the bumps, the caster bounces and the
# drive wheels' loads swing, and the encoders count the distance over the bumps rather than
# its projection on the ground.
# Guards: the law keeps tracking over rough ground from odometry; nothing tips.
name: bumpy_ground
robot: ../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 20.0
physics: {dt: 0.001, ground_friction: 0.9}
terrain: {type: heightfield, file: terrain/bumps.png, size: [20.0, 20.0], max_height: 0.05}
trajectory: {type: circle, speed: 0.5, angular_speed: 0.25, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, 0.0, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
expect:
  rms_position_error_m: {max: 0.04}    # measured 0.023
  final_position_error_m: {max: 0.08}  # measured 0.048, nearly all odometry drift
