#pragma once
// Greedy non-maximum suppression by IoU: the one NMS rule LDTrack uses (track survival, track
// birth and LDTrack as a plain detector). DeepSORT keeps its reference port of deep_sort's own
// overlap rule (deepsort_tracker.cpp), which measures overlap differently.
#include <cstddef>
#include <vector>

#include "tracker/core/box.h"

namespace ldt::tracker {

/// The candidates that survive greedy NMS, as indices into `boxes`, in descending `scores` order
/// (a stable sort: equal scores keep their input order). A candidate is suppressed when its IoU
/// with an earlier kept candidate, or with any box of `keepers` (boxes that already hold their
/// place, e.g. active tracks), is >= `iou_threshold`. `boxes` and `scores` have equal sizes.
std::vector<size_t> GreedyNms(const std::vector<Box>& boxes, const std::vector<double>& scores,
                              double iou_threshold, const std::vector<Box>& keepers = {});

}  // namespace ldt::tracker
