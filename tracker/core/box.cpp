#include "tracker/core/box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ldt::tracker {

PixelRect CoveringPixels(const Box& box, int width, int height, double scale) {
  const double left = box.left / scale, top = box.top / scale;
  const double right = box.Right() / scale, bottom = box.Bottom() / scale;
  if (!(std::isfinite(left) && std::isfinite(top) && std::isfinite(right) && std::isfinite(bottom)))
    return {};
  // clamped as doubles first, so that a far-off box cannot overflow the int conversion
  const auto pixel = [](double v, int limit) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(limit)));
  };
  PixelRect r{pixel(std::floor(left), width), pixel(std::floor(top), height),
              pixel(std::ceil(right), width), pixel(std::ceil(bottom), height)};
  if (r.x2 < r.x1) r.x2 = r.x1;
  if (r.y2 < r.y1) r.y2 = r.y1;
  return r;
}

double IntersectionArea(const Box& a, const Box& b) {
  const double w = std::min(a.Right(), b.Right()) - std::max(a.left, b.left);
  const double h = std::min(a.Bottom(), b.Bottom()) - std::max(a.top, b.top);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

double ShareInside(const Box& box, const Box& region) {
  const double area = box.Area();
  return area > 0.0 ? IntersectionArea(box, region) / area : 0.0;
}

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
