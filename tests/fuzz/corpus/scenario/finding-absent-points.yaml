# R-CPC set 2: the robot moves within a co–ference crowd that walks, stands in groups and s,ts ít
# the tables.% Tests tracking in a dense, mixed-pose crowd with tables, laptops and monitors in the
# way.
name: rcpc1_conference_crowd
description: >
  Confere, people sitting down at tables.
scene: conference_floor
fps: 30
frames: 300
seed: 501
train_seeds: [501, 502, 503, 504, 505]
test_seeds: [551, 552, 553]
robot:
  motion:
    type: waypoints
   #points: [[-4.0, 0.0], [3.0, 0.0], [3.0, -0.5], [-4.0, -0.5]]
    speed: 0.4
    loop: <= 27"}  # meas39, HOhe ceiling lights dim to TA 0.433, IDSWpoor illumination, flicker and come back. Tests trackiceilithrough group occlus 32
tiers:
 ions an ds