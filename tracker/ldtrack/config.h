#pragma once
// LDTrack configuration: network profile (SFEN, ITRN, LFEN, LBD sizes), sampling, track management
// thresholds (eq. 4-5) and training settings, in one struct with defaults and Validate().
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/config_fields.h"

namespace ldt::tracker::ldtrack {

/// The track-management fields, their ranges and meaning, for TrackManagementConfig and
/// TrackManagementOverrides alike (the same names; common/config_fields.h).
template <class Self, class Visitor>
void VisitTrackManagementFields(Self& s, Visitor& v) {
  v("sigma_cls", &s.sigma_cls, Open(0, 1),
    "score below which a track becomes inactive / above which it is born");
  v("sigma_iou", &s.sigma_iou, OpenClosed(0, 1),
    "IoU at or above which the weaker of two boxes is suppressed");
  v("n_reid", &s.n_reid, AtLeast(0), "frames an inactive track is kept for re-identification");
  // Small boxes (not in the paper): a few px of offset between two boxes on one far person 12 px
  // wide give an IoU far below sigma_iou, so duplicate tracks on that person survive the NMS.
  v("nms_min_px", &s.nms_min_px, AtLeast(0),
    "for the NMS at sigma_iou (tracks among themselves, new boxes against tracks and each "
    "other), every box is grown about its centre to at least this many px wide and tall (0: the "
    "boxes as they are)");
  v("detect_nms_iou", &s.detect_nms_iou, OpenClosed(0, 1),
    "NMS among boxes when LDTrack is used as a plain detector");
  // Birth rule for crowds (not in the paper; the defaults are the paper's rule): suppresses
  // one-frame false tracks.
  v("sigma_birth", &s.sigma_birth, ClosedOpen(0, 1),
    "a box query starts a track only with score > max(sigma_cls, sigma_birth) (0: sigma_cls)");
  v("motion_prior", &s.motion_prior, Closed(0, 1),
    "share of a track's image velocity (px/frame, smoothed over its active frames) by which its "
    "track query's reference box leads its last box, per frame since that box (0: the last box, "
    "the paper's rule)");
  // Camera-motion compensation (not in the paper; BoT-SORT's global motion compensation): a
  // turning robot moves the people in its side cameras by tens of px per frame, more than a track
  // query follows, so each track's query would be placed where the person was, not where the
  // camera now sees them.
  v("motion_compensation", &s.motion_compensation, Closed(0, 1),
    "1: before each frame's track queries, every live track's box is moved by the image motion "
    "from the last frame (a homography fitted to background features tracked by optical flow, "
    "the tracks' boxes left out; tracker/motion/camera_motion.h), so the track queries, the "
    "association and re-identification see the tracks where the camera now sees them; 0: off, "
    "the paper's rule");
  v("motion_min_px", &s.motion_min_px, AtLeast(0),
    "with motion_compensation, a frame's image motion is applied only when it moves the image "
    "centre by at least this many px of the network's input (model.input_width wide), so the "
    "small motions a track query follows by itself are left to it (0: every estimate applied)");
  v("motion_soft", &s.motion_soft, Closed(0, 1),
    "with motion_compensation, 1: only the share of a frame's image motion beyond motion_min_px "
    "is applied (the homography blended toward the identity by (shift - motion_min_px) / shift), "
    "so a motion near the gate is not applied fully in one frame and not at all in the next; 0: "
    "the whole motion once it passes the gate");
  v("motion_exit", &s.motion_exit, ClosedOpen(0, 1),
    "with motion_compensation, a track whose compensated box keeps less than this share of its "
    "area inside the frame has left the camera's view and is forgotten (a query on the clipped "
    "sliver of such a box still finds the edge of a person, and reports a box a few px wide for "
    "frames; 0: off)");
  // Part detections (not in the paper): a box query that fires on a part of a near person (a leg,
  // an arm) starts a small track inside that person's box, which IoU-based NMS lets through.
  v("birth_ioa", &s.birth_ioa, ClosedOpen(0, 1),
    "a box query does not start a track when at least this share of its area lies inside the box "
    "of an active track (0: off; IoU against the active tracks, sigma_iou, applies either way)");
  v("birth_support", &s.birth_support, Closed(0, 1),
    "1 (with support_iou > 0): a box query that birth_ioa stops, or with birth_ioa 0 every box "
    "query, starts a track only when a support box (score > sigma_cls) overlaps it at IoU >= "
    "support_iou in that frame: the plain detection sees a person there too (0: off; with "
    "support_iou 0 there are no support boxes, and birth_ioa stops such boxes)");
  v("birth_support_frames", &s.birth_support_frames, AtLeast(1),
    "with birth_support: a track that a support box let through (one birth_ioa stopped, or with "
    "birth_ioa 0 any) stays tentative, unreported, until a support box has overlapped it in this "
    "many frames, its birth frame included (with support_score, a frame its own score supports "
    "counts too); it is dropped if it turns inactive before (1: reported from its birth frame)");
  v("birth_frames", &s.birth_frames, AtLeast(1),
    "a new track is reported once active in this many consecutive frames; a tentative track that "
    "turns inactive before that is dropped (1: reported from its first frame)");
  // Track-box association (TransTrack's matching of track boxes to detection boxes; not in the
  // paper, whose rule both 0 defaults keep): a track whose query lags a moving person keeps its id
  // on the box query that found the person, instead of that box query starting a new track.
  v("adopt_iou", &s.adopt_iou, ClosedOpen(0, 1),
    "an active track takes the box of the box query it overlaps best at IoU >= this (one to one, "
    "among those that could start a track), and that box query starts no track (0: off)");
  v("reid_iou", &s.reid_iou, ClosedOpen(0, 1),
    "an inactive track whose last box overlaps an unclaimed box query (one that could start a "
    "track) at IoU >= this is reactivated on it, keeping its id (0: off)");
  // Small boxes in the association (not in TransTrack): a track query on a far person 12 px wide
  // that drifts 7 px toward a neighbour overlaps the box query that found the person again at IoU
  // 0.2, so that box query starts a new track while the drifted one stays between the two people.
  // The size is in px of the network's input, where the drift happens.
  v("match_min_px", &s.match_min_px, AtLeast(0),
    "for the adopt_iou and reid_iou matches, the track's box and the box query's are grown about "
    "their centres to at least this many px of the network's input (model.input_width wide; in a "
    "frame twice that wide, twice as many frame px) before their IoU is taken (0: the boxes as "
    "they are)");
  // Reactivation after the active tracks (not in the paper, whose NMS ranks all tracks by score):
  // an inactive track whose own query finds a person again cannot take that person from the
  // active track that holds it.
  v("active_first", &s.active_first, Closed(0, 1),
    "1: the NMS among tracks keeps the active tracks first (by score) and reactivates an inactive "
    "track only where no kept active track overlaps it at IoU >= sigma_iou; 0: all by score");
  // Continuity in the track NMS (not in the paper): of two track queries that found one person,
  // the one that was already there keeps it, so a passer-by's track does not take the id of the
  // person it walks in front of.
  v("continuity_first", &s.continuity_first, Closed(0, 1),
    "1: the NMS among tracks ranks each track by the IoU of its new box with its reference box "
    "(its last box, moved by motion_prior), not by score; 0: by score");
  // Detection support (not in the paper, whose tracks live while their own query scores): a track
  // query that drifted onto the background, or stayed where a person left, keeps scoring while
  // a plain detection finds no one there; SORT and ByteTrack end such a track for want of
  // detections. (The tracking pass's box queries cannot tell: trained on new people only, they
  // stay silent on tracked ones.)
  v("support_iou", &s.support_iou, ClosedOpen(0, 1),
    "a track counts as supported in a frame when a box of a second decoder pass without track "
    "queries (a plain detection of the frame, its encoding reused) with score > sigma_cls "
    "overlaps its box at IoU >= this; one unsupported for support_frames consecutive frames "
    "becomes inactive (and is not reactivated by its own query until supported again) (0: off)");
  v("support_frames", &s.support_frames, AtLeast(1),
    "consecutive unsupported frames after which a track becomes inactive (with support_iou > 0)");
  v("support_hold", &s.support_hold, Closed(0, 1),
    "1: a track that support made inactive is kept, unreported, for as long as its own query keeps "
    "scoring, and is reported again with its id once a support box overlaps it (it ages towards "
    "n_reid only in frames its own query misses); 0: it ages from the frame support ended it");
  v("support_score", &s.support_score, ClosedOpen(0, 1),
    "with support_iou > 0, a track whose own query scores above this in a frame counts as "
    "supported in that frame, support box or not (0: only support boxes support)");
  v("support_every", &s.support_every, AtLeast(1),
    "with support_iou > 0, the support pass runs in frames whose index is a multiple of this "
    "(1: every frame; 2: every other frame, the ones zoom_every 2 zooms, so the crop's boxes "
    "support too); a failed check counts as this many unsupported frames, and in the frames "
    "between, a track's count and state stay as the last check left them");
  // Zoomed crop at inference (not in the paper): people far down a corridor or a room are a few
  // px wide at the network's input size; a second pass over the frame's centre, magnified, finds
  // more of them, at the cost of a second network pass per frame.
  v("zoom_crop", &s.zoom_crop, ClosedOpen(0, 1),
    "share of the frame's width and height of a centred crop that the network also detects in, "
    "magnified to its input size (box queries only; boxes touching the crop's edge are dropped; "
    "about twice the inference time; ldtrack tune encodes each crop once, unless its grid varies "
    "zoom_crop; 0: off)");
  v("zoom_sigma", &s.zoom_sigma, ClosedOpen(0, 1),
    "score a box of the zoomed crop needs to be kept: the crop's boxes at or below it are dropped "
    "before track management and Detect, so the crop has its own birth threshold while the frame's "
    "boxes and the tracks keep sigma_cls (0: no extra threshold)");
  v("zoom_every", &s.zoom_every, AtLeast(1),
    "the zoomed crop is detected in frames whose index is a multiple of this (1: every frame; 2: "
    "every other frame, about 1.5 network passes per frame instead of 2); Detect, which has no "
    "frame index, always detects in it");
}

/// Track management thresholds (paper Sec. 3.1.2; TrackFormer's re-id configuration); the fields
/// are described in VisitTrackManagementFields.
struct TrackManagementConfig {
  double sigma_cls = 0.4;
  double sigma_iou = 0.9;
  int n_reid = 5;
  double nms_min_px = 0.0;
  double detect_nms_iou = 0.5;
  double sigma_birth = 0.0;
  double motion_prior = 0.0;
  int motion_compensation = 0;
  double motion_min_px = 0.0;
  int motion_soft = 0;
  double motion_exit = 0.0;
  int birth_frames = 1;
  double birth_ioa = 0.0;
  int birth_support = 0;
  int birth_support_frames = 1;
  double adopt_iou = 0.0;
  double reid_iou = 0.0;
  double match_min_px = 0.0;
  int active_first = 0;
  int continuity_first = 0;
  double zoom_crop = 0.0;
  double zoom_sigma = 0.0;
  int zoom_every = 1;
  double support_iou = 0.0;
  int support_frames = 1;
  int support_hold = 0;
  double support_score = 0.0;
  int support_every = 1;
  template <class Visitor>
  void VisitFields(Visitor& v) {
    VisitTrackManagementFields(*this, v);
  }
};

/// Track-management values a user gave (a run config's ldtrack section, a tuning grid point):
/// each set field replaces the weights' value, the unset ones keep it.
struct TrackManagementOverrides {
  std::optional<double> sigma_cls, sigma_iou, detect_nms_iou, sigma_birth, motion_prior, adopt_iou,
      reid_iou, zoom_crop, zoom_sigma, support_iou, support_score, birth_ioa, nms_min_px,
      match_min_px, motion_min_px, motion_exit;
  std::optional<int> n_reid, motion_compensation, motion_soft, birth_frames, active_first,
      continuity_first, zoom_every, support_frames, support_hold, support_every, birth_support,
      birth_support_frames;
  template <class Visitor>
  void VisitFields(Visitor& v) {
    VisitTrackManagementFields(*this, v);
  }
  /// True when any field is set.
  bool Any() const;
  /// `base` with the set fields replaced.
  TrackManagementConfig ApplyTo(TrackManagementConfig base) const;
  /// Sets every field that `later` sets (later wins).
  void Merge(const TrackManagementOverrides& later);
};

/// Network and diffusion sizes. Two named profiles (LdTrackConfig::Profile):
/// - "small" (this 2-core machine): 320 x 240, ResNet-18 widths 32-64-128-256, D 128, N_bx 100,
///   3 + 3 layers, and **two feature levels** (strides 16 and 32), a departure from the paper made
///   for 10-20 px wide people at this input size (weights/MODEL_CARD.md, "Why two levels");
/// - "paper" (Sec. 3.1.1 and 5): 640 x 480, ResNet-18 widths 64-128-256-512, D 288, N_bx 500,
///   6 + 6 layers, and **one feature level**: the paper flattens the feature map of the last
///   ResNet-18 block (stride 32) into the encoder's tokens.
struct ModelConfig {
  std::string profile = "small";
  int input_width = 320;                               // px, image resized to this
  int input_height = 240;                              // px
  std::vector<int> backbone_widths{32, 64, 128, 256};  // ResNet-18 stage widths
  int feature_levels = 2;  // backbone stages fed to the encoder, counted from the last one
                           // (small: strides 16 and 32; one level of 10 x 8 tokens at 320 x 240
                           // was too coarse for 10 px wide people; paper: 1, the last block;
                           // 4 adds stage 1, stride 4, 80 x 60 tokens at 320 x 240)
  // levels whose tokens the encoder updates, counted from the coarsest (0 = all). Finer levels are
  // then values only: the encoder's queries read them and the decoder samples their projected
  // features, at a fraction of the cost of encoding them (stride 8 at 320 x 240 is 1200 tokens).
  int encoded_levels = 0;
  int hidden_dim = 128;  // D
  int ffn_dim = 512;     // transformer feed-forward width
  int num_heads = 8;     // attention heads
  int num_points = 4;    // deformable sampling points per head and level
  int encoder_layers = 3;
  int decoder_layers = 3;
  int num_boxes = 100;  // N_bx
  // N_bx at inference (0: num_boxes). As in DiffusionDet, the decoder may sample more noise boxes
  // than it was trained with; more boxes raise recall, NMS at sigma_iou removes the duplicates.
  int inference_boxes = 0;
  int diffusion_steps = 1000;  // S of the training schedule
  int sampling_steps = 1;      // DDIM steps at inference
  double signal_scale = 2.0;   // DiffusionDet box signal scale

  /// The fields with their single-field ranges (cross-field rules: LdTrackConfig::Validate); the
  /// JSON round trip (ToJson, ConfigFromJson) and Validate walk this list.
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("profile", &profile, AnyValue(), "small, paper or tiny");
    v("input_width", &input_width, Closed(32, 4096), "px, image resized to this");
    v("input_height", &input_height, Closed(32, 4096), "px");
    v("backbone_widths", &backbone_widths, AnyValue(),
      "ResNet-18 stage widths (4, multiples of 8)");
    v("feature_levels", &feature_levels, Closed(1, 4), "backbone stages fed to the encoder");
    v("encoded_levels", &encoded_levels, AtLeast(0), "levels the encoder updates (0: all)");
    v("hidden_dim", &hidden_dim, Closed(4, 2048), "D (a multiple of 4)");
    v("ffn_dim", &ffn_dim, Closed(1, 8192), "transformer feed-forward width");
    v("num_heads", &num_heads, Closed(1, 64), "attention heads (divides D)");
    v("num_points", &num_points, Closed(1, 32), "deformable sampling points per head and level");
    v("encoder_layers", &encoder_layers, Closed(1, 24), "encoder layers");
    v("decoder_layers", &decoder_layers, Closed(1, 24), "decoder layers");
    v("num_boxes", &num_boxes, Closed(1, 5000), "N_bx in training");
    v("inference_boxes", &inference_boxes, Closed(0, 5000), "N_bx at inference (0: num_boxes)");
    v("diffusion_steps", &diffusion_steps, Closed(2, 100000), "S of the training schedule");
    v("sampling_steps", &sampling_steps, AtLeast(1),
      "DDIM steps at inference (<= diffusion_steps)");
    v("signal_scale", &signal_scale, Above(0), "DiffusionDet box signal scale");
  }
};

/// Training settings (paper Sec. 5; TrackFormer and DiffusionDet defaults where the paper is
/// silent).
struct TrainConfig {
  int64_t steps = 1000;
  int batch = 1;  // frame pairs per optimiser step (accumulated)
  double lr_backbone = 1e-5;
  double lr = 1e-4;
  // from this step on both learning rates are multiplied by lr_drop_factor (DETR / TrackFormer's
  // single drop); 0 = never
  int64_t lr_drop_step = 0;
  double lr_drop_factor = 0.1;
  double weight_decay = 1e-4;
  double grad_clip = 0.1;   // max gradient L2 norm
  double cost_class = 2.0;  // lambda_cls
  double cost_l1 = 5.0;     // lambda_L1
  double cost_giou = 2.0;   // lambda_GIoU
  double focal_alpha = 0.25;
  double focal_gamma = 2.0;
  bool aux_loss = true;   // loss on every decoder layer's output
  int min_frame_gap = 1;  // frames between T-1 and T
  int max_frame_gap = 3;
  double track_drop_prob = 0.4;   // drop a true track query
  double track_false_prob = 0.1;  // add a false track query (per true one)
  double track_min_iou = 0.2;  // matched T-1 output kept as track query if IoU with its GT >= this
  // track reference jitter (not in the paper): each track query's reference box at T is moved
  // by N(0, j) of its width and height and its sides scaled by exp(N(0, j)), so the decoder learns
  // to pull a lagging, drifted or ill-shaped track box back onto its person. 0: off
  double track_box_jitter = 0.0;
  double min_visibility = 0.1;  // ground-truth rows below this visibility are ignored
  // share of pairs whose diffusion step s is drawn from the noisiest 20% of the schedule instead
  // of uniformly (DiffusionDet: 0, uniform). One-step inference starts from pure noise, so a short
  // CPU training run gains from seeing that end more often.
  double high_noise_fraction = 0.0;
  // weight of the auxiliary centre-heatmap loss (centre_heatmap.h) on the finest feature level,
  // added to the set prediction loss at T; training only (0: off, the paper's recipe)
  double heatmap_weight = 0.0;
  // quality-aware classification (not in the paper; Generalized Focal Loss's quality focal loss):
  // a matched query's class target is 1 - q + q * IoU(its box, its ground truth), the IoU taken
  // without gradient, and the focal modulation is |target - p|^gamma. 0: the focal loss with
  // target 1 (the paper's recipe; equal up to float rounding); 1: the target is the IoU, so a
  // person's best-placed box scores highest and a mislocalised one low
  double quality_weight = 0.0;
  // one-to-many assignment in the loss at T (not in the paper; DiffusionDet-style extra
  // positives): besides its Hungarian match, a ground-truth box matched to a box query also
  // labels up to this many unmatched box queries whose boxes overlap it by IoU >=
  // extra_positive_iou (each query goes to the ground truth it overlaps most). Track queries and
  // the T-1 pass keep the one-to-one matching. 0: off
  int extra_positives = 0;
  double extra_positive_iou = 0.6;
  // hard-negative box queries (not in the paper; hard_negatives.h): up to this many padding slots
  // of each noised box set hold a box over two people standing close or over part of one (IoU
  // < 0.5 with every person), so the class head learns to score such boxes low. 0: off
  int hard_negatives = 0;
  double brightness_jitter = 0.4;  // image scale factor drawn from [1 - j, 1 + j]
  double contrast_jitter = 0.2;
  bool horizontal_flip = true;
  // zoom-in crop augmentation (not in the paper; DETR's random crop, aspect kept): this share of
  // the pairs is cut to one window, the same for both frames, whose sides are a fraction of the
  // frame's drawn from [crop_min_scale, 1], placed uniformly, then resized to the input as usual;
  // a person cut by the window keeps visibility x the share of its box inside it. 0: off
  double crop_prob = 0.0;
  double crop_min_scale = 0.6;
  // frames with people who overlap drawn more often (not in the paper): a frame T whose ground
  // truth holds two people (visibility >= min_visibility) whose boxes overlap at IoU >= overlap_iou
  // is drawn with weight 1 + overlap_weight, any other frame with weight 1. 0: off (a sequence by
  // its length, then a frame uniformly, the random stream of runs before the option)
  double overlap_weight = 0.0;
  double overlap_iou = 0.3;
  int log_every = 10;
  int checkpoint_every = 200;
  uint64_t seed = 1;

  /// The fields with their single-field ranges (cross-field rules: LdTrackConfig::Validate); the
  /// JSON round trip and Validate walk this list.
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("steps", &steps, AtLeast(1), "optimiser steps");
    v("batch", &batch, AtLeast(1), "frame pairs per optimiser step");
    v("lr_backbone", &lr_backbone, AtLeast(0), "ResNet learning rate");
    v("lr", &lr, Above(0), "learning rate of everything else");
    v("lr_drop_step", &lr_drop_step, AtLeast(0),
      "step after which both rates are x lr_drop_factor (0: never)");
    v("lr_drop_factor", &lr_drop_factor, OpenClosed(0, 1), "learning-rate drop factor");
    v("weight_decay", &weight_decay, AtLeast(0), "AdamW weight decay");
    v("grad_clip", &grad_clip, Above(0), "max gradient L2 norm");
    v("cost_class", &cost_class, AtLeast(0), "lambda_cls");
    v("cost_l1", &cost_l1, AtLeast(0), "lambda_L1");
    v("cost_giou", &cost_giou, AtLeast(0), "lambda_GIoU");
    v("focal_alpha", &focal_alpha, Closed(0, 1), "focal loss alpha");
    v("focal_gamma", &focal_gamma, AtLeast(0), "focal loss gamma");
    v("aux_loss", &aux_loss, AnyValue(), "loss on every decoder layer's output");
    v("min_frame_gap", &min_frame_gap, AtLeast(1), "frames between T-1 and T, at least");
    v("max_frame_gap", &max_frame_gap, AtLeast(1), "frames between T-1 and T, at most (>= min)");
    v("track_drop_prob", &track_drop_prob, Closed(0, 1), "drop a true track query");
    v("track_false_prob", &track_false_prob, Closed(0, 1),
      "add a false track query (per true one)");
    v("track_min_iou", &track_min_iou, Closed(0, 1),
      "IoU a T-1 output needs with its GT to be a track query");
    v("track_box_jitter", &track_box_jitter, Closed(0, 1),
      "track reference boxes moved by N(0, j) of their sides, sides scaled by exp(N(0, j))");
    v("min_visibility", &min_visibility, Closed(0, 1),
      "ground-truth rows below this visibility are ignored");
    v("high_noise_fraction", &high_noise_fraction, Closed(0, 1),
      "share of pairs whose diffusion step comes from the noisiest 20%");
    v("heatmap_weight", &heatmap_weight, AtLeast(0), "weight of the centre-heatmap loss (0: off)");
    v("quality_weight", &quality_weight, Closed(0, 1),
      "share of a matched query's class target taken from its box IoU (0: target 1)");
    v("extra_positives", &extra_positives, AtLeast(0),
      "extra box queries labelled per matched ground truth (one-to-many; 0: off)");
    v("extra_positive_iou", &extra_positive_iou, OpenClosed(0, 1),
      "IoU an extra positive's box needs with its ground truth");
    v("hard_negatives", &hard_negatives, AtLeast(0),
      "padding slots per noised box set given a box over two people or part of one (0: off)");
    v("brightness_jitter", &brightness_jitter, Closed(0, 1),
      "image scale factor in [1 - j, 1 + j]");
    v("contrast_jitter", &contrast_jitter, Closed(0, 1), "contrast factor in [1 - j, 1 + j]");
    v("horizontal_flip", &horizontal_flip, AnyValue(), "flip pairs horizontally at random");
    v("crop_prob", &crop_prob, Closed(0, 1), "share of pairs cut to a zoom-in window (0: off)");
    v("crop_min_scale", &crop_min_scale, OpenClosed(0, 1),
      "smallest side of the crop window, as a fraction of the frame's");
    v("overlap_weight", &overlap_weight, AtLeast(0),
      "extra sampling weight of frames where two people overlap (0: off)");
    v("overlap_iou", &overlap_iou, OpenClosed(0, 1),
      "IoU at which two people's boxes count as overlapping for overlap_weight");
    v("log_every", &log_every, AtLeast(1), "steps between loss rows");
    v("checkpoint_every", &checkpoint_every, AtLeast(1), "steps between checkpoints");
    v("seed", &seed, AnyValue(), "seed of weights, sampling and noise");
  }
};

/// The training options (keys of ToJson's "train" section) that may differ between a checkpoint
/// and the run that resumes it: steps, the learning rates and their drop (lr, lr_backbone,
/// lr_drop_step, lr_drop_factor) and the logging / checkpoint cadence (log_every,
/// checkpoint_every). Every other training option must match.
const std::vector<std::string>& ResumableTrainOptions();
/// The training options that differ between `stored` (a checkpoint's) and `now` and may not change
/// on resume, one "train.NAME: OLD -> NEW" entry each (values as JSON); empty when they agree.
std::vector<std::string> TrainOptionConflicts(const TrainConfig& stored, const TrainConfig& now);
/// The model settings that differ between `stored` and `now`, except the field names in `ignored`,
/// one "model.NAME: OLD -> NEW" entry each (values as JSON); empty when they agree.
std::vector<std::string> ModelConfigDifferences(const ModelConfig& stored, const ModelConfig& now,
                                                const std::vector<std::string>& ignored);

/// Everything LDTrack needs. Validate() throws ldt::InputError naming the bad field.
struct LdTrackConfig {
  ModelConfig model;
  TrackManagementConfig tracking;
  TrainConfig train;

  void Validate() const;
  /// The named profile: "small", "paper" or "tiny" (tests only); InputError otherwise.
  static LdTrackConfig Profile(const std::string& name);
};

/// The settings that only inference and tracking read and that are tuned after training
/// (model.inference_boxes and the tracking section): `to` with those of `from`.
LdTrackConfig WithInferenceSettingsOf(LdTrackConfig to, const LdTrackConfig& from);
/// Those settings in one line: "inference_boxes 200, sigma_cls 0.35, sigma_iou 0.4, n_reid 5,
/// detect_nms_iou 0.5, adopt_iou 0.5, reid_iou 0.3".
std::string InferenceSettingsSummary(const LdTrackConfig& config);

/// JSON round trip of the whole config (written beside the weights and into checkpoints): the
/// model, tracking and train sections hold every field of ModelConfig, TrackManagementConfig and
/// TrainConfig.
nlohmann::json ToJson(const LdTrackConfig& config);
/// Reads a config from JSON; missing fields (and a missing tracking or train section, as in files
/// written before those fields existed) keep the defaults of the named profile.
LdTrackConfig ConfigFromJson(const nlohmann::json& json);

}  // namespace ldt::tracker::ldtrack
