# R-CPC set 2: the robot moves within a conference crowd that walks, stands in groups and sits at
# the tables. Tests tracking in a dense, mixed-pose crowd with tables, laptops and monitors in the
# way.
name: rcpc2_conference_crowd
description: >
  Conference floor, robot on a waypoint loop through the centre; walkers between the east and
  west ends, conversation groups standing, people sitting down at tables.
scene: conference_floor
fps: 30
frames: 300
seed: 501
train_seeds: [501, 502, 503, 504, 505]
test_seeds: [551, 552, 553]
robot:
  motion:
    type: waypoints
    points: [[-4.0, 0.0], [3.0, 0.0], [3.0, -0.5], [-4.0, -0.5]]
    speed: 0.4
    loop: true
cameras: [front, left, back, right]
people:
  - count: 5
    spawn_region: spawn_west
    goal_region: goal_east
    spawn_interval: 1.0
  - count: 5
    spawn_region: spawn_east
    goal_region: goal_west
    spawn_interval: 1.2
    start_time: 0.5
  - count: 3
    spawn_region: standing_west
    behaviour: converse
  - count: 3
    spawn_region: standing_east
    behaviour: converse
  - count: 4
    spawn_region: south_aisle
    behaviour: sit
    spawn_interval: 0.5
    action_duration: 20.0
  - count: 2
    spawn_region: front
    behaviour: stand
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
  sort: {MOTA: ">= 0.71", IDF1: ">= 0.70", HOTA: ">= 0.60", IDSW: "<= 41"}  # measured MOTA 0.814, IDF1 0.805, HOTA 0.705, IDSW 27
  bytetrack: {MOTA: ">= 0.78", IDF1: ">= 0.80", HOTA: ">= 0.67", IDSW: "<= 12"}  # measured MOTA 0.881, IDF1 0.905, HOTA 0.770, IDSW 8
  deepsort: {MOTA: ">= 0.81", IDF1: ">= 0.75", HOTA: ">= 0.64", IDSW: "<= 27"}  # measured MOTA 0.910, IDF1 0.858, HOTA 0.748, IDSW 18
  ldtrack: {MOTA: ">= 0.44", IDF1: ">= 0.51", HOTA: ">= 0.39", IDSW: "<= 38"}  # measured MOTA 0.543, IDF1 0.612, HOTA 0.490, IDSW 25
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.21", IDF1: ">= 0.27", HOTA: ">= 0.28", IDSW: "<= 20"}  # measured MOTA 0.315, IDF1 0.377, HOTA 0.386, IDSW 13
      bytetrack: {MOTA: ">= 0.51", IDF1: ">= 0.66", HOTA: ">= 0.48", IDSW: "<= 3"}  # measured MOTA 0.619, IDF1 0.763, HOTA 0.588, IDSW 0
      ldtrack: {MOTA: ">= 0.56", IDF1: ">= 0.59", HOTA: ">= 0.41", IDSW: "<= 15"}  # measured MOTA 0.665, IDF1 0.692, HOTA 0.517, IDSW 10
