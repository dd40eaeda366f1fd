# Focus: similar clothing. Four people in near-identical clothes (same shirt, pattern and
# trousers, colour jitter <= 0.03) walk past each other in both directions: the hard case for
# appearance-based association (DeepSORT's re-identification features, LDTrack's latents).
name: focus_similar_clothing
description: >
  Corridor, robot still; two pairs of look-alikes walking toward each other and crossing in
  front of the front camera.
scene: corridor
fps: 30
frames: 240
seed: 1001
train_seeds: [1001, 1002, 1003]
test_seeds: [1051, 1052]
robot:
  motion:
    type: still
    pose: [-3.0, 0.0, 0.0]
cameras: [front, back]
people:
  - count: 2
    spawn_region: spawn_east
    goal_region: goal_west
    spawn_interval: 1.5
    clothing: similar
  - count: 2
    spawn_region: spawn_west
    goal_region: goal_east
    spawn_interval: 1.5
    clothing: similar
render:
  offsamples: 0
  shadowsize: 1024
  shadows: false
