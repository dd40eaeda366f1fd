# Focus: a lighting step. The ceiling lights drop to 20% at 3 s and come back at 6 s while people
# stand and walk in front of the robot; the camera's auto-exposure catches up with a lag, and the
# gain noise grows in the dark. Tests trackers' robustness to sudden brightness changes.
name: focus_lighting_step
description: >
  Corridor, robot still; three people standing, two walking; all lights step 1.0 -> 0.2 at 3 s
  and back to 1.0 at 6 s; auto-exposure time constant 0.5 s.
scene: corridor
fps: 30
frames: 270
seed: 901
train_seeds: [901, 902, 903]
test_seeds: [951, 952]
robot:
  motion:
    type: still
    pose: [-2.0, 0.0, 0.0]
cameras: [front, back]
people:
  - count: 3
    spawn_region: middle
    behaviour: stand
  - count: 2
    spawn_region: spawn_east
    goal_region: goal_west
    spawn_interval: 2.0
lighting:
  events:
    - {type: step, role: all, time: 3.0, level: 0.2}
    - {type: step, role: all, time: 6.0, level: 1.0}
camera_model:
  auto_exposure: {time_constant: 0.5}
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
  sort: {MOTA: ">= 0.74", IDF1: ">= 0.73", HOTA: ">= 0.63", IDSW: "<= 5"}  # measured MOTA 0.843, IDF1 0.837, HOTA 0.732, IDSW 2
  bytetrack: {MOTA: ">= 0.77", IDF1: ">= 0.81", HOTA: ">= 0.68", IDSW: "<= 4"}  # measured MOTA 0.877, IDF1 0.911, HOTA 0.783, IDSW 1
  deepsort: {MOTA: ">= 0.78", IDF1: ">= 0.81", HOTA: ">= 0.69", IDSW: "<= 4"}  # measured MOTA 0.881, IDF1 0.914, HOTA 0.792, IDSW 1
  ldtrack: {MOTA: ">= 0.74", IDF1: ">= 0.73", HOTA: ">= 0.63", IDSW: "<= 5"}  # measured MOTA 0.844, IDF1 0.839, HOTA 0.733, IDSW 2
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.80", IDF1: ">= 0.84", HOTA: ">= 0.73", IDSW: "<= 3"}  # measured MOTA 0.903, IDF1 0.949, HOTA 0.838, IDSW 0
      bytetrack: {MOTA: ">= 0.83", IDF1: ">= 0.86", HOTA: ">= 0.75", IDSW: "<= 3"}  # measured MOTA 0.939, IDF1 0.968, HOTA 0.855, IDSW 0
      ldtrack: {MOTA: ">= 0.82", IDF1: ">= 0.86", HOTA: ">= 0.77", IDSW: "<= 3"}  # measured MOTA 0.928, IDF1 0.964, HOTA 0.874, IDSW 0
