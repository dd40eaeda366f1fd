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
