# KTP-like (Kinect tracking precision set), robot motion "translation": an office with desks and
# partitions, up to five people walking, standing and sitting, seen by the front camera and a side
# camera. Tests tracking under the robot's translation motion pattern and occlusion by other people.
name: ktp_office_translation
description: >
  Office, robot motion translation, five people (walkers crossing the aisles, one standing, one sitting
  down at a desk); front and left (side) cameras.
scene: office
fps: 30
frames: 300
seed: 201
train_seeds: [201, 202, 203, 204, 205]
test_seeds: [251, 252, 253]
robot:
  motion:
    type: translation
    start: [-3.5, -2.5, 0.0]
    velocity: [0.35, 0.0]
    back_and_forth: true
    distance: 5.0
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
  sort: {MOTA: ">= 0.65", IDF1: ">= 0.52", HOTA: ">= 0.44", IDSW: "<= 20"}  # measured MOTA 0.755, IDF1 0.626, HOTA 0.547, IDSW 13
  bytetrack: {MOTA: ">= 0.72", IDF1: ">= 0.58", HOTA: ">= 0.46", IDSW: "<= 11"}  # measured MOTA 0.823, IDF1 0.687, HOTA 0.570, IDSW 7
  deepsort: {MOTA: ">= 0.74", IDF1: ">= 0.76", HOTA: ">= 0.58", IDSW: "<= 6"}  # measured MOTA 0.849, IDF1 0.867, HOTA 0.686, IDSW 3
  ldtrack: {MOTA: ">= 0.62", IDF1: ">= 0.59", HOTA: ">= 0.45", IDSW: "<= 9"}  # measured MOTA 0.726, IDF1 0.693, HOTA 0.557, IDSW 6
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.80", IDF1: ">= 0.84", HOTA: ">= 0.72", IDSW: "<= 4"}  # measured MOTA 0.900, IDF1 0.945, HOTA 0.829, IDSW 1
      bytetrack: {MOTA: ">= 0.84", IDF1: ">= 0.87", HOTA: ">= 0.73", IDSW: "<= 4"}  # measured MOTA 0.948, IDF1 0.971, HOTA 0.833, IDSW 1
      ldtrack: {MOTA: ">= 0.90", IDF1: ">= 0.90", HOTA: ">= 0.77", IDSW: "<= 3"}  # measured MOTA 1.000, IDF1 1.000, HOTA 0.878, IDSW 0
