# KTP-like (Kinect tracking precision set), robot motion "arc": an office with desks and
# partitions, up to five people walking, standing and sitting, seen by the front camera and a side
# camera. Tests tracking under the robot's arc motion pattern and occlusion by other people.
name: ktp_office_arc
description: >
  Office, robot motion arc, five people (walkers crossing the aisles, one standing, one sitting
  down at a desk); front and left (side) cameras.
scene: office
fps: 30
frames: 300
seed: 201
train_seeds: [201, 202, 203, 204, 205]
test_seeds: [251, 252, 253]
robot:
  motion:
    type: arc
    centre: [0.0, 0.5]
    radius: 2.5
    angular_speed: 0.15
    start_angle: -1.5708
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
  sort: {MOTA: ">= 0.70", IDF1: ">= 0.45", HOTA: ">= 0.50", IDSW: "<= 9"}  # measured MOTA 0.805, IDF1 0.560, HOTA 0.600, IDSW 6
  bytetrack: {MOTA: ">= 0.76", IDF1: ">= 0.82", HOTA: ">= 0.68", IDSW: "<= 3"}  # measured MOTA 0.868, IDF1 0.930, HOTA 0.780, IDSW 0
  deepsort: {MOTA: ">= 0.79", IDF1: ">= 0.72", HOTA: ">= 0.63", IDSW: "<= 5"}  # measured MOTA 0.892, IDF1 0.820, HOTA 0.739, IDSW 2
  ldtrack: {MOTA: ">= 0.40", IDF1: ">= 0.36", HOTA: ">= 0.34", IDSW: "<= 14"}  # measured MOTA 0.503, IDF1 0.467, HOTA 0.446, IDSW 9
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.83", IDF1: ">= 0.86", HOTA: ">= 0.73", IDSW: "<= 3"}  # measured MOTA 0.933, IDF1 0.966, HOTA 0.837, IDSW 0
      bytetrack: {MOTA: ">= 0.87", IDF1: ">= 0.88", HOTA: ">= 0.76", IDSW: "<= 3"}  # measured MOTA 0.978, IDF1 0.989, HOTA 0.863, IDSW 0
      ldtrack: {MOTA: ">= 0.90", IDF1: ">= 0.90", HOTA: ">= 0.83", IDSW: "<= 3"}  # measured MOTA 1.000, IDF1 1.000, HOTA 0.937, IDSW 0
