#pragma once
// ByteTrack's settings (Zhang et al. 2022; defaults of the official yolox/tracker for MOT17).
namespace ldt::tracker {

struct ByteTrackConfig {
  double track_thresh = 0.5;         // high-score detections: score > track_thresh
  double low_thresh = 0.1;           // low-score detections: low_thresh < score < track_thresh
  double match_thresh = 0.8;         // first stage: max (fused) 1 - IoU cost
  double second_match_thresh = 0.5;  // second stage (low-score detections): max 1 - IoU
  double unconfirmed_match_thresh = 0.7;  // unconfirmed tracks: max (fused) 1 - IoU
  double new_track_margin = 0.1;     // new tracks need score >= track_thresh + new_track_margin
  int track_buffer = 30;             // frames a lost track is kept (at 30 frames/s)
  double frame_rate = 30.0;          // frames/s; the lost-track buffer scales with it
  bool fuse_score = true;            // first and unconfirmed stages multiply IoU by the score (MOT17)
  double duplicate_iou_distance = 0.15;  // tracked/lost pairs closer than this are duplicates
  double min_box_area = 10.0;        // px^2; smaller tracks are not reported (official MOT17 eval)
  double max_aspect_ratio = 1.6;     // w / h; wider tracks are not reported (official MOT17 eval)
  // The official tracker's IoU is cython_bbox's bbox_overlaps, which counts pixels inclusively:
  // it adds 1 px to widths, heights and the intersection (the paper's IoU does not). true follows
  // the reference; false uses the plain IoU of tracker/core/box.h.
  bool pixel_inclusive_iou = true;
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

}  // namespace ldt::tracker
