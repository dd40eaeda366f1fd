#pragma once
// DeepSORT's settings (Wojke et al. 2017; deep_sort_app.py defaults and its MOT16 command line).
#include <string>

namespace ldt::tracker {

struct DeepSortConfig {
  double max_cosine_distance = 0.2;  // appearance gate: max cosine distance to a track's gallery
  int gallery_budget = 100;          // appearance vectors kept per track (nn_budget)
  double max_iou_distance = 0.7;     // second stage: max 1 - IoU for unconfirmed / age-1 tracks
  int max_age = 30;                  // frames a confirmed track survives unmatched (cascade depth)
  int n_init = 3;                    // consecutive hits before a tentative track is confirmed
  bool gate_only_position = false;   // Mahalanobis gate on (x, y) only (chi2 2 dof) vs (x, y, a, h)
  double min_detection_score = 0.3;  // detections below are dropped (deep_sort README: 0.3)
  double min_detection_height = 0.0;  // px; shorter boxes are dropped (deep_sort_app default 0)
  double nms_max_overlap = 1.0;  // deep_sort_app's NMS threshold (default 1.0: suppresses nothing)
  int max_output_time_since_update = 1;  // deep_sort_app reports confirmed tracks missed <= 1 frame
  // appearance source for detections without an embedding: "default" = the committed ReidNet
  // weights (tracker/reid/weights/reid_small.pt) when present, else the colour histogram;
  // empty = colour histogram (ColorHistogramEmbedder); otherwise a ReidNet weights file
  std::string reid_weights = "default";
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

}  // namespace ldt::tracker
