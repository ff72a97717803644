# The pixel reference of render/ (tests/tools/frame_pixels_test.cc): the paper circle
# on the kinematic model (so that physics settings cannot move it), 1 s at 3 fps, 320x240,
# follow camera: frames 000000-000002.png in this folder are what `wmrsim run
# --frames` drew before the render thread, encode thread and PNG encoder changed; the
# test decodes today's frames and asks for the same pixels.
name: reference_frames
robot: ../../../robots/paper_wmr/paper_wmr.urdf
mode: kinematic
duration: 1.0
physics: {dt: 0.001}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
render: {width: 320, height: 240, fps: 3, camera: follow}
