#include "tracker/core/greedy_nms.h"

#include <algorithm>

#include "common/error.h"

namespace ldt::tracker {

std::vector<size_t> GreedyNms(const std::vector<Box>& boxes, const std::vector<double>& scores,
                              double iou_threshold, const std::vector<Box>& keepers) {
  LDT_CHECK(boxes.size() == scores.size(), boxes.size()
                                               << " boxes but " << scores.size() << " scores");
  std::vector<size_t> order(boxes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return scores[a] > scores[b]; });
  std::vector<size_t> kept;
  const auto overlaps = [&](const Box& box) {
    for (const Box& k : keepers) {
      if (IoU(box, k) >= iou_threshold) return true;
    }
    for (size_t k : kept) {
      if (IoU(box, boxes[k]) >= iou_threshold) return true;
    }
    return false;
  };
  for (size_t i : order) {
    if (!overlaps(boxes[i])) kept.push_back(i);
  }
  return kept;
}

}  // namespace ldt::tracker
