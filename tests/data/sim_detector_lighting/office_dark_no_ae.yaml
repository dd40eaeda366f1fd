# Sim detector calibration (image term): the office of ktp_office_still under the `dark` lighting
# preset (ceiling 0.12, lamp 0.25, window 0.05) for 4 s, then every light at 1.0 for 4 s. The
# camera's auto-exposure is OFF (fixed gain 1): the dark frames really are dark, and the sim
# detector should lose most people there while keeping its lit-frame recall.
# Companion: office_dark_ae.yaml (auto-exposure on).
name: office_dark_no_ae
scene: office
fps: 30
frames: 240
seed: 201
robot:
  motion:
    type: still
    pose: [0.0, -2.5, 1.5708]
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
lighting:
  preset: dark
  events:
    - {type: step, role: all, time: 4.0, level: 1.0}
camera_model:
  auto_exposure: {enabled: false, fixed_gain: 1.0}
  jpeg: {quality: 85}
render:
  offsamples: 0
  shadowsize: 1024
  shadows: false
