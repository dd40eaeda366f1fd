# A short, low-resolution scenario for the `ldtrack run` end-to-end tests: one camera, 8 frames.
name: tiny_corridor
scene: corridor
fps: 30
frames: 8
seed: 3
robot:
  urdf: default
  motion:
    type: translation
    start: [-3.0, 0.0, 0.0]
    velocity: [0.4, 0.0]
cameras: [front]
people:
  - count: 3
    spawn_region: spawn_east
    goal_region: goal_west
    spawn_interval: 0.1
  - count: 1
    spawn: [1.5, 0.3]
    behaviour: stand
render:
  width: 160
  height: 120
  offsamples: 0
  shadowsize: 1024
  shadows: false
output:
  min_visibility: 0.1
  jpeg_quality: 90
