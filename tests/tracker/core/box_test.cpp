#include "tracker/core/box.h"

#include <gtest/gtest.h>

using ldt::tracker::Box;
using ldt::tracker::IoU;

TEST(IoU, HalfOverlap) {
  // two 10x10 boxes sharing a 5x10 strip: 50 / 150
  EXPECT_NEAR(IoU(Box{0, 0, 10, 10}, Box{5, 0, 10, 10}), 50.0 / 150.0, 1e-12);
}

TEST(IoU, IdenticalDisjointAndDegenerate) {
  EXPECT_DOUBLE_EQ(IoU(Box{1, 2, 3, 4}, Box{1, 2, 3, 4}), 1.0);
  EXPECT_DOUBLE_EQ(IoU(Box{0, 0, 1, 1}, Box{5, 5, 1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(IoU(Box{0, 0, 0, 10}, Box{0, 0, 0, 10}), 0.0);
}
