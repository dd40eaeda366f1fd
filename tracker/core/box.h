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

/// A rectangle of whole pixels, [x1, x2) x [y1, y2) (column and row indices).
struct PixelRect {
  int x1 = 0, y1 = 0, x2 = 0, y2 = 0;

  int Width() const { return x2 - x1; }
  int Height() const { return y2 - y1; }
};

/// The pixels that `box` (px, divided by `scale` first: px of an image downscaled by it) touches,
/// clipped to a `width` x `height` image: floor of its left / top, ceil of its right / bottom.
/// A box outside the image, or with a side that is not finite, gives an empty rectangle (Width()
/// or Height() 0). `scale` > 0.
PixelRect CoveringPixels(const Box& box, int width, int height, double scale = 1.0);

/// Area of the overlap of `a` and `b`, px^2 (0 when they do not overlap).
double IntersectionArea(const Box& a, const Box& b);

/// Share of `box`'s area that lies inside `region`, in [0, 1] (0 for a box of no area).
double ShareInside(const Box& box, const Box& region);

/// Intersection over union with TrackEval's conventions: a box of area <= machine epsilon has IoU 0
/// with everything; a union <= epsilon gives 0. Result in [0, 1].
double IoU(const Box& a, const Box& b);

/// Row-major IoU matrix: result[i * b.size() + j] = IoU(a[i], b[j]).
std::vector<double> IoUMatrix(const std::vector<Box>& a, const std::vector<Box>& b);

}  // namespace ldt::tracker
