#pragma once
// ByteTrack's settings (Zhang et al. 2022; defaults of the official yolox/tracker for MOT17).
#include "common/config_fields.h"

namespace ldt::tracker {

struct ByteTrackConfig {
  double track_thresh = 0.5;
  double low_thresh = 0.1;
  double match_thresh = 0.8;
  double second_match_thresh = 0.5;
  double unconfirmed_match_thresh = 0.7;
  double new_track_margin = 0.1;
  int track_buffer = 30;
  double frame_rate = 30.0;
  bool fuse_score = true;
  double duplicate_iou_distance = 0.15;
  double min_box_area = 10.0;
  double max_aspect_ratio = 1.6;
  bool pixel_inclusive_iou = true;

  /// The fields, their ranges and meaning (common/config_fields.h).
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("track_thresh", &track_thresh, Closed(0, 1), "high-score detections: score > track_thresh");
    v("low_thresh", &low_thresh, Closed(0, 1),
      "low-score detections: low_thresh < score < track_thresh (below track_thresh)");
    v("match_thresh", &match_thresh, Closed(0, 1), "first stage: max (fused) 1 - IoU cost");
    v("second_match_thresh", &second_match_thresh, Closed(0, 1),
      "second stage (low-score detections): max 1 - IoU");
    v("unconfirmed_match_thresh", &unconfirmed_match_thresh, Closed(0, 1),
      "unconfirmed tracks: max (fused) 1 - IoU");
    v("new_track_margin", &new_track_margin, AtLeast(0),
      "new tracks need score >= track_thresh + new_track_margin");
    v("track_buffer", &track_buffer, AtLeast(0), "frames a lost track is kept (at 30 frames/s)");
    v("frame_rate", &frame_rate, Above(0), "frames/s; the lost-track buffer scales with it");
    v("fuse_score", &fuse_score, AnyValue(),
      "first and unconfirmed stages multiply IoU by the score (MOT17)");
    v("duplicate_iou_distance", &duplicate_iou_distance, Closed(0, 1),
      "tracked/lost pairs closer than this (1 - IoU) are duplicates");
    v("min_box_area", &min_box_area, AtLeast(0),
      "px^2; smaller tracks are not reported (official MOT17 eval)");
    v("max_aspect_ratio", &max_aspect_ratio, Above(0),
      "w / h; wider tracks are not reported (official MOT17 eval)");
    // The official tracker's IoU is cython_bbox's bbox_overlaps, which counts pixels inclusively:
    // it adds 1 px to widths, heights and the intersection (the paper's IoU does not).
    v("pixel_inclusive_iou", &pixel_inclusive_iou, AnyValue(),
      "true: the official tracker's pixel-inclusive IoU (cython_bbox); false: the plain IoU of "
      "tracker/core/box.h");
  }
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

}  // namespace ldt::tracker
