# Focus: pose change. People sit down on chairs and stand up again, others bend over a table and
# straighten up, in full view of the robot: the box height changes by a third while the identity
# must stay. Tests sit-to-stand and bend-to-stand transitions.
name: focus_pose_change
description: >
  Furniture room, robot still; two people sit for 3 s then stand up and leave, two bend over the
  tables for 3 s then straighten, one stands by.
scene: furniture_room
fps: 30
frames: 300
seed: 1101
train_seeds: [1101, 1102, 1103]
test_seeds: [1151, 1152]
robot:
  motion:
    type: still
    pose: [-3.0, 0.0, 0.0]
cameras: [front, left, right]
people:
  - count: 2
    spawn_region: spawn_door
    behaviour: sit
    spawn_interval: 1.0
    action_duration: 3.0
  - count: 2
    spawn_region: center
    behaviour: bend
    action_duration: 3.0
  - count: 1
    spawn_region: near_board
    behaviour: stand
render:
  offsamples: 0
  shadowsize: 1024
  shadows: false

# Regression (`ldtrack regress`, see scenarios/slurm/README.md). The short tier fits CI. Its
# thresholds come from one measured run with a margin: MOTA, IDF1, HOTA at measured - 0.10
# (rounded down to 0.01), IDSW at measured + max(3, measured / 2) (rounded up).
# Full tier (the scenario as written: `ldtrack regress --tier full`), set the same way from one
# measured run of the whole scenario.
expectations:
  sort: {MOTA: ">= 0.69", IDF1: ">= 0.73", HOTA: ">= 0.63", IDSW: "<= 6"}  # measured MOTA 0.798, IDF1 0.833, HOTA 0.733, IDSW 3
  bytetrack: {MOTA: ">= 0.74", IDF1: ">= 0.81", HOTA: ">= 0.62", IDSW: "<= 3"}  # measured MOTA 0.842, IDF1 0.915, HOTA 0.724, IDSW 0
  deepsort: {MOTA: ">= 0.74", IDF1: ">= 0.81", HOTA: ">= 0.62", IDSW: "<= 4"}  # measured MOTA 0.842, IDF1 0.914, HOTA 0.728, IDSW 1
  ldtrack: {MOTA: ">= 0.78", IDF1: ">= 0.81", HOTA: ">= 0.63", IDSW: "<= 6"}  # measured MOTA 0.884, IDF1 0.915, HOTA 0.734, IDSW 3
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.53", IDF1: ">= 0.67", HOTA: ">= 0.60", IDSW: "<= 5"}  # measured MOTA 0.639, IDF1 0.778, HOTA 0.706, IDSW 2
      bytetrack: {MOTA: ">= 0.57", IDF1: ">= 0.70", HOTA: ">= 0.59", IDSW: "<= 3"}  # measured MOTA 0.677, IDF1 0.808, HOTA 0.694, IDSW 0
      ldtrack: {MOTA: ">= 0.77", IDF1: ">= 0.83", HOTA: ">= 0.64", IDSW: "<= 3"}  # measured MOTA 0.875, IDF1 0.934, HOTA 0.745, IDSW 0
