#include "tracker/core/hungarian.h"

#include <gtest/gtest.h>

#include <limits>

using ldt::tracker::MatchBelowCost;
using ldt::tracker::SolveAssignment;

TEST(Hungarian, SquareKnownOptimum) {
  // classic 3x3: optimum picks (0,1) (1,0) (2,2) with cost 1+2+2 = 5
  const std::vector<double> cost = {4, 1, 3, 2, 0, 5, 3, 2, 2};
  const auto a = SolveAssignment(cost, 3, 3);
  ASSERT_EQ(a.size(), 3u);
  double total = 0;
  for (auto [r, c] : a) total += cost[r * 3 + c];
  EXPECT_DOUBLE_EQ(total, 5.0);
  EXPECT_EQ(a[0], std::make_pair(0, 1));
  EXPECT_EQ(a[1], std::make_pair(1, 0));
  EXPECT_EQ(a[2], std::make_pair(2, 2));
}

TEST(Hungarian, RectangularTallAndWide) {
  // 3 rows x 2 cols: rows 0 and 2 take the columns
  const std::vector<double> tall = {1, 9, 9, 9, 9, 1};
  const auto a = SolveAssignment(tall, 3, 2);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], std::make_pair(0, 0));
  EXPECT_EQ(a[1], std::make_pair(2, 1));
  const std::vector<double> wide = {5, 1, 7};
  const auto b = SolveAssignment(wide, 1, 3);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0], std::make_pair(0, 1));
}

TEST(Hungarian, InfeasibleAndThresholded) {
  const double inf = std::numeric_limits<double>::infinity();
  bool feasible = true;
  const auto none = SolveAssignment({inf, inf, 1, 2}, 2, 2, &feasible);
  EXPECT_FALSE(feasible);
  EXPECT_TRUE(none.empty());
  // threshold drops the pair that would be forced
  const auto kept = MatchBelowCost({0.1, 0.9, 0.95, 0.99}, 2, 2, 0.5);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], std::make_pair(0, 0));
}

TEST(Hungarian, EmptyMatrix) {
  EXPECT_TRUE(SolveAssignment({}, 0, 4).empty());
}
