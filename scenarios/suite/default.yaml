# The default scenario (embedded in the ldtrack binary): the robot drives slowly down a corridor
# while people walk past it in both directions, overtaking and crossing in front of its cameras.
name: default_corridor
description: >
  Corridor, robot translating at 0.4 m/s, eight people walking both ways; crossings and short
  occlusions by other people in the front and back cameras.
scene: corridor
fps: 30
frames: 150
seed: 7
robot:
  urdf: default
  motion:
    type: translation
    start: [-3.0, 0.0, 0.0]
    velocity: [0.4, 0.0]
cameras: [front, left, back, right]
people:
  - count: 4
    spawn_region: spawn_east
    goal_region: goal_west
    spawn_interval: 0.8
  - count: 3
    spawn_region: spawn_west
    goal_region: goal_east
    start_time: 0.0
    spawn_interval: 1.0
  - count: 1
    spawn: [2.0, 0.9]
    behaviour: stand
render:
  offsamples: 0
  shadowsize: 1024
  shadows: false
output:
  min_visibility: 0.1
  jpeg_quality: 95

# Regression (`ldtrack regress`, see scenarios/slurm/README.md). The short tier fits CI. Its
# thresholds come from one measured run with a margin: MOTA, IDF1, HOTA at measured - 0.10
# (rounded down to 0.01), IDSW at measured + max(3, measured / 2) (rounded up).
# Full tier (the scenario as written: `ldtrack regress --tier full`), set the same way from one
# measured run of the whole scenario.
expectations:
  sort: {MOTA: ">= 0.73", IDF1: ">= 0.80", HOTA: ">= 0.70", IDSW: "<= 3"}  # measured MOTA 0.830, IDF1 0.908, HOTA 0.802, IDSW 0
  bytetrack: {MOTA: ">= 0.79", IDF1: ">= 0.81", HOTA: ">= 0.70", IDSW: "<= 6"}  # measured MOTA 0.894, IDF1 0.913, HOTA 0.805, IDSW 3
  deepsort: {MOTA: ">= 0.80", IDF1: ">= 0.85", HOTA: ">= 0.74", IDSW: "<= 3"}  # measured MOTA 0.908, IDF1 0.952, HOTA 0.842, IDSW 0
  ldtrack: {MOTA: ">= 0.65", IDF1: ">= 0.75", HOTA: ">= 0.61", IDSW: "<= 4"}  # measured MOTA 0.752, IDF1 0.855, HOTA 0.711, IDSW 1
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.39", IDF1: ">= 0.51", HOTA: ">= 0.43", IDSW: "<= 6"}  # measured MOTA 0.492, IDF1 0.619, HOTA 0.537, IDSW 3
      bytetrack: {MOTA: ">= 0.57", IDF1: ">= 0.66", HOTA: ">= 0.53", IDSW: "<= 4"}  # measured MOTA 0.675, IDF1 0.766, HOTA 0.639, IDSW 1
      ldtrack: {MOTA: ">= 0.64", IDF1: ">= 0.73", HOTA: ">= 0.55", IDSW: "<= 4"}  # measured MOTA 0.744, IDF1 0.832, HOTA 0.659, IDSW 1
