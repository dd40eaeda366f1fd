# R-CPC set 1: the robot guides a crowd from the lobby down the corridor; followers keep behind it
# while other people cross its path and pass close in front of its cameras. Four cameras. Tests
# frequent crossings, short full occlusions and followers that stay in the back camera.
name: rcpc1_guide_corridor
description: >
  Lobby to corridor, robot on waypoints at 0.6 m/s; six followers; walkers crossing from the
  entrance to the north and back, others coming out of the corridor toward the lobby.
scene: lobby
fps: 30
frames: 300
seed: 401
train_seeds: [401, 402, 403, 404, 405, 406]
test_seeds: [451, 452, 453]
robot:
  motion:
    type: waypoints
    points: [[0.0, -2.0], [0.0, 0.0], [7.0, 0.0], [15.0, 0.0]]
    speed: 0.6
cameras: [front, left, back, right]
people:
  - count: 6
    spawn_region: lobby
    behaviour: follow_robot
  - count: 4
    spawn_region: entrance
    goal_region: spawn_north
    spawn_interval: 1.2
  - count: 4
    spawn_region: spawn_north
    goal_region: entrance
    spawn_interval: 1.5
    start_time: 0.5
  - count: 3
    spawn_region: corridor_end
    goal_region: lobby
    spawn_interval: 2.0
  - count: 2
    spawn_region: reception
    behaviour: converse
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
  sort: {MOTA: ">= 0.61", IDF1: ">= 0.46", HOTA: ">= 0.42", IDSW: "<= 107"}  # measured MOTA 0.714, IDF1 0.563, HOTA 0.523, IDSW 71
  bytetrack: {MOTA: ">= 0.68", IDF1: ">= 0.61", HOTA: ">= 0.49", IDSW: "<= 90"}  # measured MOTA 0.784, IDF1 0.711, HOTA 0.595, IDSW 60
  deepsort: {MOTA: ">= 0.69", IDF1: ">= 0.57", HOTA: ">= 0.47", IDSW: "<= 95"}  # measured MOTA 0.798, IDF1 0.673, HOTA 0.574, IDSW 63
  ldtrack: {MOTA: ">= 0.54", IDF1: ">= 0.49", HOTA: ">= 0.41", IDSW: "<= 74"}  # measured MOTA 0.640, IDF1 0.598, HOTA 0.510, IDSW 49
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.55", IDF1: ">= 0.60", HOTA: ">= 0.50", IDSW: "<= 7"}  # measured MOTA 0.653, IDF1 0.709, HOTA 0.602, IDSW 4
      bytetrack: {MOTA: ">= 0.58", IDF1: ">= 0.70", HOTA: ">= 0.54", IDSW: "<= 4"}  # measured MOTA 0.683, IDF1 0.805, HOTA 0.644, IDSW 1
      ldtrack: {MOTA: ">= 0.58", IDF1: ">= 0.68", HOTA: ">= 0.53", IDSW: "<= 5"}  # measured MOTA 0.683, IDF1 0.783, HOTA 0.635, IDSW 2
