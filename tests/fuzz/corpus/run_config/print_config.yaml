# ldtrack run --config FILE.yaml: every section and key with its default value, range and
# meaning (ldtrack: unset keys keep the LDTrack weights' JSON values). Give only what you
# change; an unknown section or key is an error.
sort:
  max_age: 1  # >= 0; frames a track survives without a matched detection
  min_hits: 3  # >= 0; consecutive hits before a track is reported
  iou_threshold: 0.3  # in [0, 1]; minimum IoU of an accepted detection-track pair
  min_detection_score: 0  # in [0, 1]; detections below this score are ignored (sort.py: none)
deepsort:
  max_cosine_distance: 0.2  # in [0, 2]; appearance gate: max cosine distance to a track's gallery
  gallery_budget: 100  # >= 1; appearance vectors kept per track (nn_budget)
  max_iou_distance: 0.7  # in [0, 1]; second stage: max 1 - IoU for unconfirmed / age-1 tracks
  max_age: 30  # >= 1; frames a confirmed track survives unmatched (cascade depth)
  n_init: 3  # >= 1; consecutive hits before a tentative track is confirmed
  gate_only_position: false  # Mahalanobis gate on (x, y) only (chi2, 2 dof) instead of (x, y, a, h)
  min_detection_score: 0.3  # in [0, 1]; detections below are dropped (deep_sort README: 0.3)
  max_output_time_since_update: 1  # >= 0; deep_sort_app reports confirmed tracks missed at most this many frames
  reid_weights: "default"  # appearance source for detections without an embedding: "default" = the committed ReidNet weights (tracker/reid/weights/reid_small.pt) when present, else the colour histogram; "" = colour histogram; otherwise a ReidNet weights file
  min_detection_height: 0  # >= 0; px; shorter boxes are dropped (deep_sort_app default 0)
  nms_max_overlap: 1  # >= 0; deep_sort_app's NMS threshold (1.0: suppresses nothing)
bytetrack:
  track_thresh: 0.5  # in [0, 1]; high-score detections: score > track_thresh
  low_thresh: 0.1  # in [0, 1]; low-score detections: low_thresh < score < track_thresh (below track_thresh)
  match_thresh: 0.8  # in [0, 1]; first stage: max (fused) 1 - IoU cost
  second_match_thresh: 0.5  # in [0, 1]; second stage (low-score detections): max 1 - IoU
  unconfirmed_match_thresh: 0.7  # in [0, 1]; unconfirmed tracks: max (fused) 1 - IoU
  new_track_margin: 0.1  # >= 0; new tracks need score >= track_thresh + new_track_margin
  track_buffer: 30  # >= 0; frames a lost track is kept (at 30 frames/s)
  frame_rate: 30  # > 0; frames/s; the lost-track buffer scales with it
  fuse_score: true  # first and unconfirmed stages multiply IoU by the score (MOT17)
  duplicate_iou_distance: 0.15  # in [0, 1]; tracked/lost pairs closer than this (1 - IoU) are duplicates
  min_box_area: 10  # >= 0; px^2; smaller tracks are not reported (official MOT17 eval)
  max_aspect_ratio: 1.6  # > 0; w / h; wider tracks are not reported (official MOT17 eval)
  pixel_inclusive_iou: true  # true: the official tracker's pixel-inclusive IoU (cython_bbox); false: the plain IoU of tracker/core/box.h
ldtrack:
  # sigma_cls:   # in (0, 1); score below which a track becomes inactive / above which it is born
  # sigma_iou:   # in (0, 1]; IoU at or above which the weaker of two boxes is suppressed
  # n_reid:   # >= 0; frames an inactive track is kept for re-identification
  # nms_min_px:   # >= 0; for the NMS at sigma_iou (tracks among themselves, new boxes against tracks and each other), every box is grown about its centre to at least this many px wide and tall (0: the boxes as they are)
  # detect_nms_iou:   # in (0, 1]; NMS among boxes when LDTrack is used as a plain detector
  # sigma_birth:   # in [0, 1); a box query starts a track only with score > max(sigma_cls, sigma_birth) (0: sigma_cls)
  # motion_prior:   # in [0, 1]; share of a track's image velocity (px/frame, smoothed over its active frames) by which its track query's reference box leads its last box, per frame since that box (0: the last box, the paper's rule)
  # motion_compensation:   # in [0, 1]; 1: before each frame's track queries, every live track's box is moved by the image motion from the last frame (a homography fitted to background features tracked by optical flow, the tracks' boxes left out; tracker/motion/camera_motion.h), so the track queries, the association and re-identification see the tracks where the camera now sees them; 0: off, the paper's rule
  # motion_min_px:   # >= 0; with motion_compensation, a frame's image motion is applied only when it moves the image centre by at least this many px of the network's input (model.input_width wide), so the small motions a track query follows by itself are left to it (0: every estimate applied)
  # motion_soft:   # in [0, 1]; with motion_compensation, 1: only the share of a frame's image motion beyond motion_min_px is applied (the homography blended toward the identity by (shift - motion_min_px) / shift), so a motion near the gate is not applied fully in one frame and not at all in the next; 0: the whole motion once it passes the gate
  # motion_exit:   # in [0, 1); with motion_compensation, a track whose compensated box keeps less than this share of its area inside the frame has left the camera's view and is forgotten (a query on the clipped sliver of such a box still finds the edge of a person, and reports a box a few px wide for frames; 0: off)
  # birth_ioa:   # in [0, 1); a box query does not start a track when at least this share of its area lies inside the box of an active track (0: off; IoU against the active tracks, sigma_iou, applies either way)
  # birth_support:   # in [0, 1]; 1 (with support_iou > 0): a box query that birth_ioa stops, or with birth_ioa 0 every box query, starts a track only when a support box (score > sigma_cls) overlaps it at IoU >= support_iou in that frame: the plain detection sees a person there too (0: off; with support_iou 0 there are no support boxes, and birth_ioa stops such boxes)
  # birth_support_frames:   # >= 1; with birth_support: a track that a support box let through (one birth_ioa stopped, or with birth_ioa 0 any) stays tentative, unreported, until a support box has overlapped it in this many frames, its birth frame included (with support_score, a frame its own score supports counts too); it is dropped if it turns inactive before (1: reported from its birth frame)
  # birth_frames:   # >= 1; a new track is reported once active in this many consecutive frames; a tentative track that turns inactive before that is dropped (1: reported from its first frame)
  # adopt_iou:   # in [0, 1); an active track takes the box of the box query it overlaps best at IoU >= this (one to one, among those that could start a track), and that box query starts no track (0: off)
  # reid_iou:   # in [0, 1); an inactive track whose last box overlaps an unclaimed box query (one that could start a track) at IoU >= this is reactivated on it, keeping its id (0: off)
  # match_min_px:   # >= 0; for the adopt_iou and reid_iou matches, the track's box and the box query's are grown about their centres to at least this many px of the network's input (model.input_width wide; in a frame twice that wide, twice as many frame px) before their IoU is taken (0: the boxes as they are)
  # active_first:   # in [0, 1]; 1: the NMS among tracks keeps the active tracks first (by score) and reactivates an inactive track only where no kept active track overlaps it at IoU >= sigma_iou; 0: all by score
  # continuity_first:   # in [0, 1]; 1: the NMS among tracks ranks each track by the IoU of its new box with its reference box (its last box, moved by motion_prior), not by score; 0: by score
  # support_iou:   # in [0, 1); a track counts as supported in a frame when a box of a second decoder pass without track queries (a plain detection of the frame, its encoding reused) with score > sigma_cls overlaps its box at IoU >= this; one unsupported for support_frames consecutive frames becomes inactive (and is not reactivated by its own query until supported again) (0: off)
  # support_frames:   # >= 1; consecutive unsupported frames after which a track becomes inactive (with support_iou > 0)
  # support_hold:   # in [0, 1]; 1: a track that support made inactive is kept, unreported, for as long as its own query keeps scoring, and is reported again with its id once a support box overlaps it (it ages towards n_reid only in frames its own query misses); 0: it ages from the frame support ended it
  # support_score:   # in [0, 1); with support_iou > 0, a track whose own query scores above this in a frame counts as supported in that frame, support box or not (0: only support boxes support)
  # support_every:   # >= 1; with support_iou > 0, the support pass runs in frames whose index is a multiple of this (1: every frame; 2: every other frame, the ones zoom_every 2 zooms, so the crop's boxes support too); a failed check counts as this many unsupported frames, and in the frames between, a track's count and state stay as the last check left them
  # zoom_crop:   # in [0, 1); share of the frame's width and height of a centred crop that the network also detects in, magnified to its input size (box queries only; boxes touching the crop's edge are dropped; about twice the inference time; ldtrack tune encodes each crop once, unless its grid varies zoom_crop; 0: off)
  # zoom_sigma:   # in [0, 1); score a box of the zoomed crop needs to be kept: the crop's boxes at or below it are dropped before track management and Detect, so the crop has its own birth threshold while the frame's boxes and the tracks keep sigma_cls (0: no extra threshold)
  # zoom_every:   # >= 1; the zoomed crop is detected in frames whose index is a multiple of this (1: every frame; 2: every other frame, about 1.5 network passes per frame instead of 2); Detect, which has no frame index, always detects in it
  weights: ""  # LDTrack tracker and detector weights (.pt with its .json); empty: the committed weights
sim_detector:
  p_max: 0.98  # in [0, 1]; detection probability of an ideal person
  visibility_mid: 0.2  # logistic midpoint in visibility
  visibility_scale: 0.04  # > 0; logistic scale in visibility
  height_mid_px: 25  # logistic midpoint in box height (px)
  height_scale_px: 5  # > 0; logistic scale in box height (px)
  lighting_mid: 0.2  # logistic midpoint in frame lighting (the fallback for objects without an image measurement)
  lighting_scale: 0.04  # > 0; logistic scale in frame lighting
  contrast_mid: 7  # >= 0; logistic midpoint in the person's image contrast (grey levels, 0-255)
  contrast_scale: 1  # > 0; logistic scale in image contrast (grey levels)
  snr_mid: 1.5  # >= 0; logistic midpoint in contrast / noise sigma
  snr_scale: 0.3  # > 0; logistic scale in contrast / noise sigma
  noise_floor: 0.5  # > 0; grey levels: noise below this counts as this much (8-bit quantisation), so a clean render does not divide by zero
  position_sigma: 0.03  # >= 0; centre jitter, fraction of w (x) and h (y)
  size_sigma: 0.05  # in [0, 0.5); relative jitter of w and h
  visible_pull_start: 0.6  # in (0, 1]; below this visibility the box moves toward the visible box
  visible_pull_max: 0.8  # in [0, 1]; fraction of the way at visibility 0
  false_positives_per_frame: 0.3  # >= 0; Poisson mean
  fp_min_height_px: 40  # > 0; false positive heights uniform in [fp_min_height_px, fp_max_height_fraction * H]
  fp_max_height_fraction: 0.6  # in (0, 1]; see fp_min_height_px
  fp_min_aspect: 0.35  # > 0; false positive w / h uniform in [fp_min_aspect, fp_max_aspect] (min <= max)
  fp_max_aspect: 0.45  # > 0; see fp_min_aspect
  true_score_min: 0.3  # in [0, 1); true scores in [true_score_min, 1]
  true_score_concentration: 7  # >= 0; true scores: Beta(1 + c q, true_score_beta)
  true_score_beta: 3  # > 0; see true_score_concentration
  fp_score_min: 0.1  # in [0, 1); false positive scores in [fp_score_min, fp_score_max] (min < max)
  fp_score_max: 0.6  # in (0, 1]; see fp_score_min
hog:
  hit_threshold: 0  # SVM margin a window needs (detectMultiScale hitThreshold)
  scale: 1.05  # > 1; pyramid scale step
  win_stride_px: 8  # >= 1; window stride (px)
  padding_px: 8  # >= 0; image padding (px)
  group_threshold: 2  # >= 0; detectMultiScale finalThreshold (window grouping)
  upscale: 1  # > 0; image resize factor before detection (boxes mapped back)
  score_slope: 2  # > 0; score = logistic(score_slope * (weight - score_offset))
  score_offset: 0.5  # see score_slope
  correct_window_margin: true  # shrink each window to the person as peopledetect.cpp does (false keeps the raw window)
  margin_left_fraction: 0.1  # in [0, 1]; of the window width, added to x
  margin_top_fraction: 0.07  # in [0, 1]; of the window height, added to y
  kept_width_fraction: 0.8  # in (0, 1]; of the window width
  kept_height_fraction: 0.8  # in (0, 1]; of the window height
