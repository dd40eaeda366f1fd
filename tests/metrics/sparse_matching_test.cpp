// The sparse maximum-weight matching behind Identity: equal to a dense Hungarian on random graphs,
// unmatched where no edge pays, and the private "stay unmatched" node that lets a matched left
// node step aside.
#include <gtest/gtest.h>

#include <random>

#include "metrics/sparse_matching.h"
#include "tracker/core/hungarian.h"

namespace ldt::metrics {
namespace {

// maximum matching weight by TrackEval's construction: (L+R)^2 dense assignment with dummies
double DenseMaxWeight(int L, int R, const std::vector<WeightedEdge>& edges) {
  std::vector<double> w(static_cast<size_t>(L) * R, 0.0);
  for (const auto& e : edges) w[static_cast<size_t>(e.left) * R + e.right] = e.weight;
  const int N = L + R;
  std::vector<double> cost(static_cast<size_t>(N) * N, 0.0);
  for (int l = 0; l < L; ++l)
    for (int r = 0; r < R; ++r)
      cost[static_cast<size_t>(l) * N + r] = -w[static_cast<size_t>(l) * R + r];
  double total = 0.0;
  for (const auto& [r, c] : tracker::SolveAssignment(cost, N, N))
    if (r < L && c < R) total += w[static_cast<size_t>(r) * R + c];
  return total;
}

TEST(SparseMatching, EqualsTheDenseOptimumOnRandomSparseGraphs) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int L = std::uniform_int_distribution<int>(0, 25)(rng);
    const int R = std::uniform_int_distribution<int>(0, 40)(rng);
    const double density = std::uniform_real_distribution<double>(0.02, 0.5)(rng);
    std::vector<WeightedEdge> edges;
    for (int l = 0; l < L; ++l)
      for (int r = 0; r < R; ++r)
        if (std::uniform_real_distribution<double>(0, 1)(rng) < density)
          edges.push_back(
              {l, r, static_cast<double>(std::uniform_int_distribution<int>(1, 60)(rng))});
    SCOPED_TRACE("trial " + std::to_string(trial));
    const SparseMatching m = MaxWeightMatching(L, R, edges);
    EXPECT_EQ(m.total_weight, DenseMaxWeight(L, R, edges));
    // a valid matching: each right node at most once, only along edges
    std::vector<int> used(R, 0);
    for (int l = 0; l < L; ++l) {
      const int r = m.right_of_left[l];
      if (r < 0) continue;
      ASSERT_LT(r, R);
      EXPECT_EQ(++used[r], 1);
      bool edge = false;
      for (const auto& e : edges) edge = edge || (e.left == l && e.right == r);
      EXPECT_TRUE(edge);
    }
  }
}

TEST(SparseMatching, WeightNotCardinality) {
  // l0-r0 (10) alone beats l0-r1 (1) + l1-r0 (1)... and l1 then stays unmatched
  const SparseMatching m = MaxWeightMatching(2, 2, {{0, 0, 10}, {0, 1, 1}, {1, 0, 1}});
  EXPECT_EQ(m.total_weight, 10.0);
  EXPECT_EQ(m.right_of_left[0], 0);
  EXPECT_EQ(m.right_of_left[1], -1);
  // a matched node steps aside to its private node when that pays: l1 takes r0 (9), l0 leaves (2)
  const SparseMatching s = MaxWeightMatching(2, 1, {{0, 0, 2}, {1, 0, 9}});
  EXPECT_EQ(s.total_weight, 9.0);
  EXPECT_EQ(s.right_of_left[0], -1);
  EXPECT_EQ(s.right_of_left[1], 0);
  EXPECT_EQ(MaxWeightMatching(3, 0, {}).total_weight, 0.0);
}

}  // namespace
}  // namespace ldt::metrics
