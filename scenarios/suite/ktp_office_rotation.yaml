# KTP-like (Kinect tracking precision set), robot motion "rotation": an office with desks and
# partitions, up to five people walking, standing and sitting, seen by the front camera and a side
# camera. Tests tracking under the robot's rotation motion pattern and occlusion by other people.
name: ktp_office_rotation
description: >
  Office, robot motion rotation, five people (walkers crossing the aisles, one standing, one sitting
  down at a desk); front and left (side) cameras.
scene: office
fps: 30
frames: 300
seed: 201
train_seeds: [201, 202, 203, 204, 205]
test_seeds: [251, 252, 253]
robot:
  motion:
    type: rotation
    pose: [0.0, -2.5, 0.0]
    yaw_rate: 0.4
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
  sort: {MOTA: ">= 0.73", IDF1: ">= 0.81", HOTA: ">= 0.64", IDSW: "<= 3"}  # measured MOTA 0.838, IDF1 0.912, HOTA 0.742, IDSW 0
  bytetrack: {MOTA: ">= 0.78", IDF1: ">= 0.83", HOTA: ">= 0.64", IDSW: "<= 3"}  # measured MOTA 0.884, IDF1 0.939, HOTA 0.741, IDSW 0
  deepsort: {MOTA: ">= 0.77", IDF1: ">= 0.83", HOTA: ">= 0.64", IDSW: "<= 3"}  # measured MOTA 0.876, IDF1 0.937, HOTA 0.747, IDSW 0
  ldtrack: {MOTA: ">= 0.86", IDF1: ">= 0.87", HOTA: ">= 0.76", IDSW: "<= 3"}  # measured MOTA 0.960, IDF1 0.980, HOTA 0.864, IDSW 0
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.74", IDF1: ">= 0.81", HOTA: ">= 0.67", IDSW: "<= 3"}  # measured MOTA 0.842, IDF1 0.914, HOTA 0.772, IDSW 0
      bytetrack: {MOTA: ">= 0.81", IDF1: ">= 0.85", HOTA: ">= 0.67", IDSW: "<= 3"}  # measured MOTA 0.912, IDF1 0.954, HOTA 0.771, IDSW 0
      ldtrack: {MOTA: ">= 0.89", IDF1: ">= 0.89", HOTA: ">= 0.80", IDSW: "<= 3"}  # measured MOTA 0.994, IDF1 0.997, HOTA 0.905, IDSW 0
