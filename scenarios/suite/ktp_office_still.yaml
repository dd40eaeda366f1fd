# KTP-like (Kinect tracking precision set), robot motion "still": an office with desks and
# partitions, up to five people walking, standing and sitting, seen by the front camera and a side
# camera. Tests tracking under the robot's still motion pattern and occlusion by other people.
name: ktp_office_still
description: >
  Office, robot motion still, five people (walkers crossing the aisles, one standing, one sitting
  down at a desk); front and left (side) cameras.
scene: office
fps: 30
frames: 300
seed: 201
train_seeds: [201, 202, 203, 204, 205]
test_seeds: [251, 252, 253]
robot:
  motion:
    type: still
    pose: [0.0, -2.5, 1.5708]
cameras: [front, left]
people:
  - count: 2
    spawn_region: spawn_door
    waypoints: [[0.0, -0.8], [0.0, 3.5]]
    goal_region: north_aisle
    spawn_interval: 2.0
  - count: 1
    spawn_region: spawn_east
    goal_region: spawn_door
    start_time: 1.0
  - count: 1
    spawn: [1.5, 1.5]
    behaviour: stand
  - count: 1
    spawn_region: north_aisle
    behaviour: sit
    action_duration: 6.0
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
  sort: {MOTA: ">= 0.74", IDF1: ">= 0.57", HOTA: ">= 0.52", IDSW: "<= 7"}  # measured MOTA 0.843, IDF1 0.672, HOTA 0.621, IDSW 4
  bytetrack: {MOTA: ">= 0.79", IDF1: ">= 0.84", HOTA: ">= 0.66", IDSW: "<= 3"}  # measured MOTA 0.892, IDF1 0.944, HOTA 0.768, IDSW 0
  deepsort: {MOTA: ">= 0.81", IDF1: ">= 0.85", HOTA: ">= 0.68", IDSW: "<= 3"}  # measured MOTA 0.914, IDF1 0.956, HOTA 0.789, IDSW 0
  ldtrack: {MOTA: ">= 0.72", IDF1: ">= 0.59", HOTA: ">= 0.52", IDSW: "<= 12"}  # measured MOTA 0.826, IDF1 0.692, HOTA 0.623, IDSW 8
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.75", IDF1: ">= 0.82", HOTA: ">= 0.70", IDSW: "<= 3"}  # measured MOTA 0.853, IDF1 0.921, HOTA 0.807, IDSW 0
      bytetrack: {MOTA: ">= 0.82", IDF1: ">= 0.85", HOTA: ">= 0.70", IDSW: "<= 3"}  # measured MOTA 0.920, IDF1 0.958, HOTA 0.809, IDSW 0
      ldtrack: {MOTA: ">= 0.86", IDF1: ">= 0.87", HOTA: ">= 0.78", IDSW: "<= 3"}  # measured MOTA 0.960, IDF1 0.980, HOTA 0.887, IDSW 0
