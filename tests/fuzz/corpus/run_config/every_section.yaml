sort: {max_age: 4, iou_threshold: 0.25}
deepsort: {n_init: 2, reid_weights: ""}
bytetrack: {track_thresh: 0.6, fuse_score: false}
ldtrack: {sigma_cls: 0.35, n_reid: 8}
sim_detector: {p_max: 0.9}
hog: {upscale: 2.0}
