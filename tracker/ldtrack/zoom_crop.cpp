#include "tracker/ldtrack/zoom_crop.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ldt::tracker::ldtrack {

CropRect CentredCrop(int width, int height, double share) {
  LDT_CHECK(width > 0 && height > 0 && share > 0.0 && share < 1.0,
            "zoom crop of share " << share << " in a " << width << " x " << height << " frame");
  CropRect c;
  c.width = std::max(1, static_cast<int>(std::lround(share * width)));
  c.height = std::max(1, static_cast<int>(std::lround(share * height)));
  c.left = (width - c.width) / 2;
  c.top = (height - c.height) / 2;
  return c;
}

std::vector<QueryOutput> CropBoxesInFrame(std::vector<QueryOutput> boxes, const CropRect& crop,
                                          double edge_px, double min_score) {
  std::vector<QueryOutput> kept;
  kept.reserve(boxes.size());
  for (QueryOutput& q : boxes) {
    if (!(q.score > min_score)) continue;
    const Box& b = q.box;
    if (b.left < edge_px || b.top < edge_px || b.left + b.width > crop.width - edge_px ||
        b.top + b.height > crop.height - edge_px)
      continue;
    q.box.left += crop.left;
    q.box.top += crop.top;
    kept.push_back(std::move(q));
  }
  return kept;
}

}  // namespace ldt::tracker::ldtrack
