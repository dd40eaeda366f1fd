#pragma once
// DeepSORT's settings (Wojke et al. 2017; deep_sort_app.py defaults and its MOT16 command line).
#include <string>

#include "common/config_fields.h"

namespace ldt::tracker {

struct DeepSortConfig {
  double max_cosine_distance = 0.2;
  int gallery_budget = 100;
  double max_iou_distance = 0.7;
  int max_age = 30;
  int n_init = 3;
  bool gate_only_position = false;
  double min_detection_score = 0.3;
  int max_output_time_since_update = 1;
  std::string reid_weights = "default";
  double min_detection_height = 0.0;
  double nms_max_overlap = 1.0;

  /// The fields, their ranges and meaning (common/config_fields.h).
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("max_cosine_distance", &max_cosine_distance, Closed(0, 2),
      "appearance gate: max cosine distance to a track's gallery");
    v("gallery_budget", &gallery_budget, AtLeast(1),
      "appearance vectors kept per track (nn_budget)");
    v("max_iou_distance", &max_iou_distance, Closed(0, 1),
      "second stage: max 1 - IoU for unconfirmed / age-1 tracks");
    v("max_age", &max_age, AtLeast(1),
      "frames a confirmed track survives unmatched (cascade depth)");
    v("n_init", &n_init, AtLeast(1), "consecutive hits before a tentative track is confirmed");
    v("gate_only_position", &gate_only_position, AnyValue(),
      "Mahalanobis gate on (x, y) only (chi2, 2 dof) instead of (x, y, a, h)");
    v("min_detection_score", &min_detection_score, Closed(0, 1),
      "detections below are dropped (deep_sort README: 0.3)");
    v("max_output_time_since_update", &max_output_time_since_update, AtLeast(0),
      "deep_sort_app reports confirmed tracks missed at most this many frames");
    v("reid_weights", &reid_weights, AnyValue(),
      "appearance source for detections without an embedding: \"default\" = the committed ReidNet "
      "weights (tracker/reid/weights/reid_small.pt) when present, else the colour histogram; "
      "\"\" = colour histogram; otherwise a ReidNet weights file");
    v("min_detection_height", &min_detection_height, AtLeast(0),
      "px; shorter boxes are dropped (deep_sort_app default 0)");
    v("nms_max_overlap", &nms_max_overlap, AtLeast(0),
      "deep_sort_app's NMS threshold (1.0: suppresses nothing)");
  }
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

}  // namespace ldt::tracker
