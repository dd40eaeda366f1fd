# Focus: furniture occlusion. People walk behind the tables, the board and the shelf of the
# furniture room while the robot watches; the visible box shrinks to the upper body or vanishes
# while the full box continues. Tests full-vs-visible boxes and tracks through furniture.
name: focus_furniture_occlusion
description: >
  Furniture room, robot still at the west side; walkers cross the room behind the furniture and
  one person passes behind the board.
scene: furniture_room
fps: 30
frames: 240
seed: 801
train_seeds: [801, 802, 803]
test_seeds: [851, 852]
robot:
  motion:
    type: still
    pose: [-3.0, 0.0, 0.0]
cameras: [front, left, right]
people:
  - count: 2
    spawn_region: spawn_west
    goal_region: goal_east
    spawn_interval: 2.0
  - count: 2
    spawn_region: spawn_east
    waypoints: [[2.5, 1.3]]
    goal_region: goal_west
    spawn_interval: 2.5
  - count: 1
    spawn_region: near_shelf
    behaviour: bend
    action_duration: 3.0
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
  sort: {MOTA: ">= 0.76", IDF1: ">= 0.68", HOTA: ">= 0.59", IDSW: "<= 8"}  # measured MOTA 0.867, IDF1 0.784, HOTA 0.693, IDSW 5
  bytetrack: {MOTA: ">= 0.82", IDF1: ">= 0.86", HOTA: ">= 0.65", IDSW: "<= 3"}  # measured MOTA 0.926, IDF1 0.962, HOTA 0.754, IDSW 0
  deepsort: {MOTA: ">= 0.83", IDF1: ">= 0.72", HOTA: ">= 0.55", IDSW: "<= 6"}  # measured MOTA 0.930, IDF1 0.821, HOTA 0.657, IDSW 3
  ldtrack: {MOTA: ">= 0.64", IDF1: ">= 0.68", HOTA: ">= 0.53", IDSW: "<= 6"}  # measured MOTA 0.741, IDF1 0.789, HOTA 0.632, IDSW 3
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.56", IDF1: ">= 0.55", HOTA: ">= 0.47", IDSW: "<= 8"}  # measured MOTA 0.667, IDF1 0.653, HOTA 0.580, IDSW 5
      bytetrack: {MOTA: ">= 0.74", IDF1: ">= 0.81", HOTA: ">= 0.59", IDSW: "<= 3"}  # measured MOTA 0.845, IDF1 0.916, HOTA 0.694, IDSW 0
      ldtrack: {MOTA: ">= 0.76", IDF1: ">= 0.83", HOTA: ">= 0.57", IDSW: "<= 3"}  # measured MOTA 0.869, IDF1 0.930, HOTA 0.671, IDSW 0
