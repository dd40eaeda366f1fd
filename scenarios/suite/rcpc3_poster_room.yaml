# R-CPC set 3: from the entrance into a poster room with presenters at their boards and visitors
# gathered in front of them; up to 18 people in one camera frame. Tests crowded frames with many
# partial occlusions and presenters gesturing.
name: rcpc3_poster_room
description: >
  Poster room, robot drives in from the foyer through the entrance along the aisle; six
  presenters gesturing, audience groups at six posters, visitors walking the aisle.
scene: poster_room
fps: 30
frames: 300
seed: 601
train_seeds: [601, 602, 603, 604]
test_seeds: [651, 652, 653]
robot:
  motion:
    type: waypoints
    points: [[-10.5, 0.0], [-7.3, 0.0], [-4.5, 0.0]]
    speed: 0.5
cameras: [front, left, back, right]
people:
  - {count: 1, spawn_region: presenter_0, behaviour: present}
  - {count: 1, spawn_region: presenter_1, behaviour: present}
  - {count: 1, spawn_region: presenter_2, behaviour: present}
  - {count: 1, spawn_region: presenter_3, behaviour: present}
  - {count: 1, spawn_region: presenter_4, behaviour: present}
  - {count: 1, spawn_region: presenter_5, behaviour: present}
  - {count: 3, spawn_region: audience_0, behaviour: converse}
  - {count: 3, spawn_region: audience_1, behaviour: converse}
  - {count: 3, spawn_region: audience_2, behaviour: converse}
  - {count: 3, spawn_region: audience_3, behaviour: converse}
  - {count: 2, spawn_region: audience_4, behaviour: stand}
  - {count: 2, spawn_region: audience_5, behaviour: stand}
  - count: 3
    spawn_region: aisle
    goal_region: room_east
    spawn_interval: 1.0
  - count: 3
    spawn_region: room_east
    goal_region: entrance
    spawn_interval: 1.5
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
  sort: {MOTA: ">= 0.56", IDF1: ">= 0.58", HOTA: ">= 0.47", IDSW: "<= 51"}  # measured MOTA 0.663, IDF1 0.680, HOTA 0.572, IDSW 34
  bytetrack: {MOTA: ">= 0.63", IDF1: ">= 0.70", HOTA: ">= 0.52", IDSW: "<= 24"}  # measured MOTA 0.731, IDF1 0.806, HOTA 0.628, IDSW 16
  deepsort: {MOTA: ">= 0.66", IDF1: ">= 0.68", HOTA: ">= 0.53", IDSW: "<= 30"}  # measured MOTA 0.770, IDF1 0.782, HOTA 0.634, IDSW 20
  # ldtrack's lines, here and in tiers.short, only detect change: at MOTA 0.17-0.30 they say
  # nothing about quality (its detector misses most of the poster room's crowd; MODEL_CARD.md)
  ldtrack: {MOTA: ">= 0.19", IDF1: ">= 0.31", HOTA: ">= 0.21", IDSW: "<= 35"}  # measured MOTA 0.296, IDF1 0.412, HOTA 0.316, IDSW 23
tiers:
  short:
    frames: 120
    cameras: [front]
    width: 320
    height: 240
    expectations:
      sort: {MOTA: ">= 0.20", IDF1: ">= 0.28", HOTA: ">= 0.30", IDSW: "<= 50"}  # measured MOTA 0.308, IDF1 0.382, HOTA 0.403, IDSW 33
      bytetrack: {MOTA: ">= 0.36", IDF1: ">= 0.49", HOTA: ">= 0.39", IDSW: "<= 8"}  # measured MOTA 0.461, IDF1 0.598, HOTA 0.499, IDSW 5
      # ldtrack's line only detects change: at MOTA 0.17 (320 x 240, front camera) a threshold of
      # 0.07 says that the tracker still runs, not that it tracks (MODEL_CARD.md: resolution)
      ldtrack: {MOTA: ">= 0.07", IDF1: ">= 0.24", HOTA: ">= 0.23", IDSW: "<= 5"}  # measured MOTA 0.172, IDF1 0.349, HOTA 0.336, IDSW 2
