#pragma once
// SORT's settings (Bewley et al. 2016; defaults of sort.py).
#include "common/config_fields.h"

namespace ldt::tracker {

struct SortConfig {
  int max_age = 1;
  int min_hits = 3;
  double iou_threshold = 0.3;
  double min_detection_score = 0.0;

  /// The fields, their ranges and meaning (common/config_fields.h).
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("max_age", &max_age, AtLeast(0), "frames a track survives without a matched detection");
    v("min_hits", &min_hits, AtLeast(0), "consecutive hits before a track is reported");
    v("iou_threshold", &iou_threshold, Closed(0, 1),
      "minimum IoU of an accepted detection-track pair");
    v("min_detection_score", &min_detection_score, Closed(0, 1),
      "detections below this score are ignored (sort.py: none)");
  }
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

}  // namespace ldt::tracker
