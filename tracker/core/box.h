#pragma once
// Axis-aligned image boxes in pixels, MOTChallenge convention: (left, top, width, height) with
// right = left + width, bottom = top + height; x to the right, y down, origin at the image's
// top-left pixel corner.
#include <vector>

namespace ldt::tracker {

struct Box {
  double left = 0.0;    // px
  double top = 0.0;     // px
  double width = 0.0;   // px
  double height = 0.0;  // px

  double Right() const { return left + width; }
  double Bottom() const { return top + height; }
  double Area() const { return width * height; }
  double CenterX() const { return left + 0.5 * width; }
  double CenterY() const { return top + 0.5 * height; }
  /// Builds a box from its corners (x1, y1) top-left and (x2, y2) bottom-right, in px.
  static Box FromCorners(double x1, double y1, double x2, double y2) {
    return Box{x1, y1, x2 - x1, y2 - y1};
  }
};

/// Intersection over union with TrackEval's conventions: a box of area <= machine epsilon has IoU 0
/// with everything; a union <= epsilon gives 0. Result in [0, 1].
double IoU(const Box& a, const Box& b);

/// Row-major IoU matrix: result[i * b.size() + j] = IoU(a[i], b[j]).
std::vector<double> IoUMatrix(const std::vector<Box>& a, const std::vector<Box>& b);

}  // namespace ldt::tracker
