# Frames benchmark (tools/dev/bench frames): 10 s of scenarios/paper_circle.yaml in physics
# mode with `--frames --video`, 300 frames at 640x480 and 30 fps, as a whole process.
# Compared with the serial limit render_benchmark --serial-limit measures: the same 300
# frames rendered bare, x264 veryfast encoding 300 frames, FFmpeg writing 300 PNGs at
# compression level 1, one after another.
name: frames_10s
robot: ../../robots/paper_wmr/paper_wmr.urdf
mode: physics
duration: 10.0
physics: {dt: 0.001, ground_friction: 0.9}
trajectory: {type: circle, speed: 1.0, angular_speed: 1.0, start: [0.0, 0.0, 0.0]}
initial_pose: [0.0, -0.5, 0.0]
controller:
  type: improved_smc
  period: 0.1
  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}
  limits: {v: 1.5, w: 1.5}
render: {width: 640, height: 480, fps: 30, camera: follow}
