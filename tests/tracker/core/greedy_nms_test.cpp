// Greedy NMS: score order with stable ties, the >= threshold, and keepers that hold their place.
#include "tracker/core/greedy_nms.h"

#include <gtest/gtest.h>

namespace ldt::tracker {
namespace {

TEST(GreedyNms, KeepsTheBestOfEachOverlappingGroupInScoreOrder) {
  const std::vector<Box> boxes{{0, 0, 10, 10}, {1, 0, 10, 10}, {50, 50, 10, 10}, {0, 1, 10, 10}};
  const std::vector<double> scores{0.5, 0.9, 0.7, 0.2};
  EXPECT_EQ(GreedyNms(boxes, scores, 0.5), (std::vector<size_t>{1, 2}));
  // a threshold above every IoU keeps all, in descending score order
  EXPECT_EQ(GreedyNms(boxes, scores, 0.99), (std::vector<size_t>{1, 2, 0, 3}));
}

TEST(GreedyNms, TiesKeepInputOrderAndTheThresholdIsInclusive) {
  // IoU of the two boxes is exactly 1/3 (overlap 5x10 of two 10x10 boxes: 50 / 150)
  const std::vector<Box> boxes{{0, 0, 10, 10}, {5, 0, 10, 10}};
  EXPECT_EQ(GreedyNms(boxes, {0.8, 0.8}, 1.0 / 3.0), (std::vector<size_t>{0}));
  EXPECT_EQ(GreedyNms(boxes, {0.8, 0.8}, 0.34), (std::vector<size_t>{0, 1}));
}

TEST(GreedyNms, KeepersSuppressWithoutBeingReturned) {
  const std::vector<Box> boxes{{0, 0, 10, 10}, {50, 50, 10, 10}};
  EXPECT_EQ(GreedyNms(boxes, {0.9, 0.1}, 0.5, {{1, 1, 10, 10}}), (std::vector<size_t>{1}));
  EXPECT_TRUE(GreedyNms({}, {}, 0.5).empty());
}

}  // namespace
}  // namespace ldt::tracker
