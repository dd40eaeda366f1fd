#include "tracker/core/box.h"

#include <algorithm>
#include <limits>

namespace ldt::tracker {

double IoU(const Box& a, const Box& b) {
  // same operation order as TrackEval's _calculate_box_ious (ltrb corners, eps guards)
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double ax2 = a.left + a.width, ay2 = a.top + a.height;
  const double bx2 = b.left + b.width, by2 = b.top + b.height;
  const double iw = std::max(std::min(ax2, bx2) - std::max(a.left, b.left), 0.0);
  const double ih = std::max(std::min(ay2, by2) - std::max(a.top, b.top), 0.0);
  // disjoint boxes: TrackEval's formula gives 0 / union = 0 for them too (no division needed)
  if (iw == 0.0 || ih == 0.0) return 0.0;
  double intersection = iw * ih;
  const double area_a = (ax2 - a.left) * (ay2 - a.top);
  const double area_b = (bx2 - b.left) * (by2 - b.top);
  double union_area = area_a + area_b - intersection;
  if (area_a <= kEps || area_b <= kEps) intersection = 0.0;
  if (union_area <= kEps) {
    intersection = 0.0;
    union_area = 1.0;
  }
  return intersection / union_area;
}

std::vector<double> IoUMatrix(const std::vector<Box>& a, const std::vector<Box>& b) {
  std::vector<double> out(a.size() * b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) out[i * b.size() + j] = IoU(a[i], b[j]);
  return out;
}

}  // namespace ldt::tracker
