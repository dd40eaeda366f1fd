#include "tracker/core/box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using ldt::tracker::Box;
using ldt::tracker::CoveringPixels;
using ldt::tracker::IoU;
using ldt::tracker::PixelRect;

TEST(IoU, HalfOverlap) {
  // two 10x10 boxes sharing a 5x10 strip: 50 / 150
  EXPECT_NEAR(IoU(Box{0, 0, 10, 10}, Box{5, 0, 10, 10}), 50.0 / 150.0, 1e-12);
}

TEST(IoU, IdenticalDisjointAndDegenerate) {
  EXPECT_DOUBLE_EQ(IoU(Box{1, 2, 3, 4}, Box{1, 2, 3, 4}), 1.0);
  EXPECT_DOUBLE_EQ(IoU(Box{0, 0, 1, 1}, Box{5, 5, 1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(IoU(Box{0, 0, 0, 10}, Box{0, 0, 0, 10}), 0.0);
}

// every pixel a box touches, floor / ceil, clipped to the image; a downscale divides first
TEST(CoveringPixels, FloorCeilClipAndScale) {
  const PixelRect r = CoveringPixels(Box{2.5, 3.2, 4.0, 5.0}, 100, 50);  // x 2.5-6.5, y 3.2-8.2
  EXPECT_EQ(r.x1, 2);
  EXPECT_EQ(r.y1, 3);
  EXPECT_EQ(r.x2, 7);
  EXPECT_EQ(r.y2, 9);
  EXPECT_EQ(r.Width(), 5);
  EXPECT_EQ(r.Height(), 6);
  const PixelRect clipped = CoveringPixels(Box{-10, 40, 30, 30}, 100, 50);
  EXPECT_EQ(clipped.x1, 0);
  EXPECT_EQ(clipped.x2, 20);
  EXPECT_EQ(clipped.y1, 40);
  EXPECT_EQ(clipped.y2, 50);
  const PixelRect half = CoveringPixels(Box{10, 10, 20, 20}, 100, 50, 4.0);  // 2.5-7.5 px
  EXPECT_EQ(half.x1, 2);
  EXPECT_EQ(half.x2, 8);
}

// outside the image, inverted or not finite: empty, never an overflowed int
TEST(CoveringPixels, EmptyForBoxesOutsideOrNotFinite) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double nan = std::nan("");
  for (const Box& b : {Box{200, 10, 5, 5}, Box{-30, 10, 5, 5}, Box{10, 10, -5, 5},
                       Box{1e300, 1e300, 1e300, 1e300}, Box{nan, 0, 5, 5}, Box{0, 0, kInf, 5}}) {
    const PixelRect r = CoveringPixels(b, 100, 50);
    EXPECT_TRUE(r.Width() == 0 || r.Height() == 0) << b.left << " " << b.width;
    EXPECT_GE(r.x1, 0);
    EXPECT_LE(r.x2, 100);
  }
}

// the share of a box inside a region: half a box over the region's edge, all, none, no area
TEST(ShareInside, HalfAllNoneAndEmpty) {
  using ldt::tracker::ShareInside;
  const Box frame{0, 0, 640, 480};
  EXPECT_DOUBLE_EQ(ShareInside(Box{-10, 100, 20, 50}, frame), 0.5);
  EXPECT_DOUBLE_EQ(ShareInside(Box{10, 100, 20, 50}, frame), 1.0);
  EXPECT_DOUBLE_EQ(ShareInside(Box{700, 100, 20, 50}, frame), 0.0);
  EXPECT_DOUBLE_EQ(ShareInside(Box{10, 100, 0, 50}, frame), 0.0);
}
