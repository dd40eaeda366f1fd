# Baselines on the LDTrack detector with thresholds matched to LDTrack's (Table 1's ld* columns,
# compare_on_test_seeds.sh): every tracker starts a track from a box scored >= 0.4, LDTrack's
# sigma_cls in the committed weights, and does so at once (LDTrack needs no confirmation hits).
# (MODEL_CARD's Table 1 was measured at 0.35, the weights' sigma_cls then.)
ldtrack:
  sigma_cls: 0.2          # the detector hands every box above 0.2 to the baselines
sort:
  min_hits: 1
  min_detection_score: 0.4
deepsort:
  n_init: 1
  min_detection_score: 0.4
bytetrack:
  track_thresh: 0.3       # new tracks at >= 0.4 (track_thresh + new_track_margin); 0.2-0.3 are its low boxes
