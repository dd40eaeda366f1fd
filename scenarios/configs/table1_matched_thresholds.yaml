# Baselines on the LDTrack detector with thresholds matched to LDTrack's (Table 1's ld* columns,
# compare_on_test_seeds.sh): every tracker starts a track from a box scored >= 0.35, LDTrack's
# sigma_cls in the committed weights, and does so at once (LDTrack needs no confirmation hits).
ldtrack:
  sigma_cls: 0.2          # the detector hands every box above 0.2 to the baselines
sort:
  min_hits: 1
  min_detection_score: 0.35
deepsort:
  n_init: 1
  min_detection_score: 0.35
bytetrack:
  track_thresh: 0.25      # new tracks at >= 0.35 (track_thresh + new_track_margin); 0.2-0.25 are its low boxes
