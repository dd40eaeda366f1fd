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
  sort: {MOTA: ">= 0.48", IDF1: ">= 0.36", HOTA: ">= 0.31", IDSW: "<= 23"}  # measured MOTA 0.583, IDF1 0.468, HOTA 0.415, IDSW 15
  bytetrack: {MOTA: ">= 0.63", IDF1: ">= 0.72", HOTA: ">= 0.55", IDSW: "<= 5"}  # measured MOTA 0.734, IDF1 0.822, HOTA 0.654, IDSW 2
  deepsort: {MOTA: ">= 0.70", IDF1: ">= 0.59", HOTA: ">= 0.53", IDSW: "<= 7"}  # measured MOTA 0.810, IDF1 0.692, HOTA 0.639, IDSW 4
  ldtrack: {MOTA: ">= 0.62", IDF1: ">= 0.64", HOTA: ">= 0.51", IDSW: "<= 7"}  # measured MOTA 0.725, IDF1 0.744, HOTA 0.619, IDSW 4
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.57", IDF1: ">= 0.69", HOTA: ">= 0.52", IDSW: "<= 5"}  # measured MOTA 0.675, IDF1 0.797, HOTA 0.625, IDSW 2
      bytetrack: {MOTA: ">= 0.70", IDF1: ">= 0.79", HOTA: ">= 0.63", IDSW: "<= 3"}  # measured MOTA 0.806, IDF1 0.892, HOTA 0.734, IDSW 0
      ldtrack: {MOTA: ">= 0.78", IDF1: ">= 0.84", HOTA: ">= 0.74", IDSW: "<= 3"}  # measured MOTA 0.883, IDF1 0.942, HOTA 0.846, IDSW 0
