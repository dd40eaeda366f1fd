# IOD-like (indoor dark hallway): groups of up to six people walk together down a hallway past the
# robot while the ceiling lights dim to poor illumination, flicker and come back. Tests tracking
# through group occlusions and lighting changes (auto-exposure lag, gain noise in the dark).
name: iod_hallway_groups
description: >
  Hallway, robot translating slowly; walking groups of 6, 4, 3 and 2 in both directions; lights
  ramp down to 15% (poor illumination), flicker, then step back to full.
scene: corridor
fps: 30
frames: 300
seed: 101
train_seeds: [101, 102, 103, 104, 105, 106]
test_seeds: [151, 152, 153]
robot:
  motion:
    type: translation
    start: [-2.0, 0.0, 0.0]
    velocity: [0.25, 0.0]
cameras: [front, left, back, right]
people:
  - count: 6
    spawn_region: spawn_east
    goal_region: goal_west
    walk_together: true
  - count: 4
    spawn_region: spawn_west
    goal_region: goal_east
    walk_together: true
    start_time: 1.0
  - count: 3
    spawn_region: spawn_east
    goal_region: goal_west
    walk_together: true
    start_time: 4.0
  - count: 2
    spawn_region: spawn_west
    goal_region: goal_east
    walk_together: true
    start_time: 5.5
lighting:
  preset: normal
  events:
    - {type: ramp, role: all, time: 2.0, end_time: 3.5, level: 0.15}
    - {type: flicker, role: ceiling, time: 5.0, end_time: 6.5, frequency: 6, depth: 0.6}
    - {type: step, role: all, time: 8.0, level: 1.0}
camera_model:
  auto_exposure: {time_constant: 0.6, max_gain: 6}
  noise: {sigma_per_gain: 1.2}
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
  sort: {MOTA: ">= 0.67", IDF1: ">= 0.70", HOTA: ">= 0.58", IDSW: "<= 24"}  # measured MOTA 0.779, IDF1 0.810, HOTA 0.689, IDSW 16
  bytetrack: {MOTA: ">= 0.74", IDF1: ">= 0.79", HOTA: ">= 0.62", IDSW: "<= 8"}  # measured MOTA 0.844, IDF1 0.891, HOTA 0.724, IDSW 5
  deepsort: {MOTA: ">= 0.77", IDF1: ">= 0.78", HOTA: ">= 0.63", IDSW: "<= 24"}  # measured MOTA 0.875, IDF1 0.887, HOTA 0.738, IDSW 16
  ldtrack: {MOTA: ">= 0.50", IDF1: ">= 0.59", HOTA: ">= 0.44", IDSW: "<= 27"}  # measured MOTA 0.604, IDF1 0.691, HOTA 0.546, IDSW 18
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.38", IDF1: ">= 0.40", HOTA: ">= 0.29", IDSW: "<= 29"}  # measured MOTA 0.482, IDF1 0.509, HOTA 0.400, IDSW 19
      bytetrack: {MOTA: ">= 0.60", IDF1: ">= 0.66", HOTA: ">= 0.48", IDSW: "<= 7"}  # measured MOTA 0.700, IDF1 0.767, HOTA 0.581, IDSW 4
      ldtrack: {MOTA: ">= 0.43", IDF1: ">= 0.58", HOTA: ">= 0.43", IDSW: "<= 4"}  # measured MOTA 0.533, IDF1 0.682, HOTA 0.539, IDSW 1
