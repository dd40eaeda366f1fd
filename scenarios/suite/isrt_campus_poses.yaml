# ISRT-like (campus room): people sitting at tables, leaning/bending over them and standing, with
# chairs, tables, a board and a shelf in front of them. Tests tracking through pose changes and
# occlusion by furniture and equipment.
name: isrt_campus_poses
description: >
  Furniture room, robot still then slowly rotating; two people sit down, two bend over tables,
  a conversation pair stands by the board, walkers pass behind furniture.
scene: furniture_room
fps: 30
frames: 300
seed: 301
train_seeds: [301, 302, 303, 304]
test_seeds: [351, 352]
robot:
  motion:
    type: rotation
    pose: [-2.5, 0.0, 0.0]
    yaw_rate: 0.12
cameras: [front, left, back, right]
people:
  - count: 2
    spawn_region: spawn_door
    behaviour: sit
    spawn_interval: 1.5
    action_duration: 5.0
  - count: 2
    spawn_region: center
    behaviour: bend
    action_duration: 4.0
  - count: 2
    spawn_region: near_board
    behaviour: converse
  - count: 2
    spawn_region: spawn_west
    goal_region: goal_east
    spawn_interval: 2.5
  - count: 1
    spawn_region: spawn_east
    goal_region: goal_door
    start_time: 3.0
camera_model:
  jpeg: {quality: 85}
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
  sort: {MOTA: ">= 0.66", IDF1: ">= 0.66", HOTA: ">= 0.53", IDSW: "<= 15"}  # measured MOTA 0.764, IDF1 0.760, HOTA 0.637, IDSW 10
  bytetrack: {MOTA: ">= 0.73", IDF1: ">= 0.78", HOTA: ">= 0.60", IDSW: "<= 7"}  # measured MOTA 0.836, IDF1 0.886, HOTA 0.706, IDSW 4
  deepsort: {MOTA: ">= 0.74", IDF1: ">= 0.68", HOTA: ">= 0.53", IDSW: "<= 18"}  # measured MOTA 0.846, IDF1 0.787, HOTA 0.633, IDSW 12
  ldtrack: {MOTA: ">= 0.58", IDF1: ">= 0.66", HOTA: ">= 0.54", IDSW: "<= 7"}  # measured MOTA 0.690, IDF1 0.762, HOTA 0.647, IDSW 4
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.43", IDF1: ">= 0.59", HOTA: ">= 0.50", IDSW: "<= 4"}  # measured MOTA 0.533, IDF1 0.698, HOTA 0.604, IDSW 1
      bytetrack: {MOTA: ">= 0.53", IDF1: ">= 0.64", HOTA: ">= 0.54", IDSW: "<= 5"}  # measured MOTA 0.634, IDF1 0.741, HOTA 0.649, IDSW 2
      ldtrack: {MOTA: ">= 0.64", IDF1: ">= 0.73", HOTA: ">= 0.60", IDSW: "<= 3"}  # measured MOTA 0.747, IDF1 0.835, HOTA 0.706, IDSW 0
