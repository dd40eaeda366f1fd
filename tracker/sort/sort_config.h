#pragma once
// SORT's settings (Bewley et al. 2016; defaults of sort.py).
namespace ldt::tracker {

struct SortConfig {
  int max_age = 1;                    // frames a track survives without a matched detection
  int min_hits = 3;                   // consecutive hits before a track is reported
  double iou_threshold = 0.3;         // minimum IoU of an accepted detection-track pair
  double min_detection_score = 0.0;   // detections below this score are ignored (sort.py: none)
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

}  // namespace ldt::tracker
