# Focus: two people crossing with a full occlusion. The robot stands still; one person stands 4 m
# in front of the front camera, another walks across 1.5 m in front of it at 1.0 m/s and hides
# the far one completely for a short, fixed stretch of frames (its length is set by the walker's
# speed: slower walking, longer occlusion). For tuning the re-identification window N_reid.
name: focus_crossing_occlusion
description: >
  Corridor, robot still; a walker at 1.0 m/s crosses 1.5 m in front of the front camera and fully
  hides a person standing 4 m away for a few frames, then a second walker repeats it.
scene: corridor
fps: 30
frames: 240
seed: 701
train_seeds: [701, 702, 703]
test_seeds: [751, 752]
robot:
  motion:
    type: still
    pose: [0.0, 0.0, 0.0]
cameras: [front]
people:
  - count: 1
    spawn: [4.0, 0.0]
    behaviour: stand
  - count: 1
    spawn: [1.5, -1.2]
    waypoints: [[1.5, 1.2]]
    speed: 1.0
    start_time: 1.0
    leave_at_end: false
  - count: 1
    spawn: [1.7, 1.2]
    waypoints: [[1.7, -1.2]]
    speed: 1.0
    start_time: 5.0
    leave_at_end: false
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
  sort: {MOTA: ">= 0.78", IDF1: ">= 0.56", HOTA: ">= 0.53", IDSW: "<= 6"}  # measured MOTA 0.880, IDF1 0.668, HOTA 0.633, IDSW 3
  bytetrack: {MOTA: ">= 0.85", IDF1: ">= 0.87", HOTA: ">= 0.74", IDSW: "<= 3"}  # measured MOTA 0.957, IDF1 0.978, HOTA 0.847, IDSW 0
  deepsort: {MOTA: ">= 0.87", IDF1: ">= 0.88", HOTA: ">= 0.76", IDSW: "<= 3"}  # measured MOTA 0.978, IDF1 0.989, HOTA 0.865, IDSW 0
  ldtrack: {MOTA: ">= 0.88", IDF1: ">= 0.89", HOTA: ">= 0.81", IDSW: "<= 3"}  # measured MOTA 0.989, IDF1 0.994, HOTA 0.910, IDSW 0
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.83", IDF1: ">= 0.59", HOTA: ">= 0.63", IDSW: "<= 4"}  # measured MOTA 0.932, IDF1 0.695, HOTA 0.731, IDSW 1
      bytetrack: {MOTA: ">= 0.87", IDF1: ">= 0.88", HOTA: ">= 0.75", IDSW: "<= 3"}  # measured MOTA 0.976, IDF1 0.988, HOTA 0.856, IDSW 0
      ldtrack: {MOTA: ">= 0.90", IDF1: ">= 0.90", HOTA: ">= 0.82", IDSW: "<= 3"}  # measured MOTA 1.000, IDF1 1.000, HOTA 0.922, IDSW 0
