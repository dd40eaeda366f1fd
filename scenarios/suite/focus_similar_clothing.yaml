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

# Regression (`ldtrack regress`, see scenarios/slurm/README.md). The short tier fits CI. Its
# thresholds come from one measured run with a margin: MOTA, IDF1, HOTA at measured - 0.10
# (rounded down to 0.01), IDSW at measured + max(3, measured / 2) (rounded up).
# Full tier (the scenario as written: `ldtrack regress --tier full`), set the same way from one
# measured run of the whole scenario.
expectations:
  sort: {MOTA: ">= 0.79", IDF1: ">= 0.84", HOTA: ">= 0.70", IDSW: "<= 3"}  # measured MOTA 0.894, IDF1 0.944, HOTA 0.809, IDSW 0
  bytetrack: {MOTA: ">= 0.84", IDF1: ">= 0.87", HOTA: ">= 0.74", IDSW: "<= 3"}  # measured MOTA 0.946, IDF1 0.973, HOTA 0.846, IDSW 0
  deepsort: {MOTA: ">= 0.86", IDF1: ">= 0.88", HOTA: ">= 0.75", IDSW: "<= 3"}  # measured MOTA 0.963, IDF1 0.981, HOTA 0.855, IDSW 0
  ldtrack: {MOTA: ">= 0.75", IDF1: ">= 0.80", HOTA: ">= 0.65", IDSW: "<= 11"}  # measured MOTA 0.858, IDF1 0.907, HOTA 0.759, IDSW 7
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.02", IDF1: ">= 0.06", HOTA: ">= 0.00", IDSW: "<= 9"}  # measured MOTA 0.123, IDF1 0.160, HOTA 0.102, IDSW 6
      bytetrack: {MOTA: ">= 0.42", IDF1: ">= 0.59", HOTA: ">= 0.39", IDSW: "<= 3"}  # measured MOTA 0.528, IDF1 0.691, HOTA 0.497, IDSW 0
      # ldtrack's line only detects change: 2 people about 26 px tall, and one box a few pixels
      # off on one of them moves MOTA by 0.5 (the stage-9 weights measured 0.595 here, the
      # stage-10 weights 0.067 but 0.738 on the full tier, and 0.318 with the track-box
      # association on; MODEL_CARD.md, "Stage 10" and "track-box association on")
      ldtrack: {MOTA: ">= 0.90", IDF1: ">= 0.90", HOTA: ">= 0.74", IDSW: "<= 3"}  # measured MOTA 1.000, IDF1 1.000, HOTA 0.844, IDSW 0
