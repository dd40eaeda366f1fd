// The per-timestep matching shortcut: on matrices whose gains do and do not compete, with ties and
// with more rows than columns, it returns exactly the gainful pairs of SciPy's solver.
#include <gtest/gtest.h>

#include <random>

#include "common/error.h"
#include "metrics/frame_assignment.h"
#include "tracker/core/hungarian.h"

namespace ldt::metrics {
namespace {

tracker::Assignment SolverGainfulPairs(const std::vector<double>& cost, int rows, int cols) {
  tracker::Assignment out;
  for (const auto& [i, j] : tracker::SolveAssignment(cost, rows, cols))
    if (cost[static_cast<size_t>(i) * cols + j] < 0.0) out.emplace_back(i, j);
  return out;
}

TEST(FrameAssignment, EqualsTheSolversGainfulPairsOnRandomFrames) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int shortcut_frames = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int rows = std::uniform_int_distribution<int>(1, 12)(rng);
    const int cols = std::uniform_int_distribution<int>(1, 12)(rng);
    const double density = std::uniform_real_distribution<double>(0.0, 0.3)(rng);
    const bool coarse = trial % 3 == 0;  // few distinct values: ties between pairs
    std::vector<double> cost(static_cast<size_t>(rows) * cols, trial % 2 ? -0.0 : 0.0);
    for (double& c : cost)
      if (unit(rng) < density)
        c = coarse ? -std::uniform_int_distribution<int>(1, 2)(rng) : -unit(rng) - 1e-9;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const tracker::Assignment fast = AssignGainfulPairs(cost, rows, cols);
    EXPECT_EQ(fast, SolverGainfulPairs(cost, rows, cols));
    // count the frames the shortcut decides (gains forming a matching)
    std::vector<int> per_row(rows, 0), per_col(cols, 0);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        if (cost[static_cast<size_t>(i) * cols + j] < 0.0) ++per_row[i], ++per_col[j];
    bool matching = true;
    for (int n : per_row) matching = matching && n <= 1;
    for (int n : per_col) matching = matching && n <= 1;
    shortcut_frames += matching;
  }
  EXPECT_GT(shortcut_frames, 300);  // both paths are exercised
  EXPECT_LT(shortcut_frames, 1700);
}

TEST(FrameAssignment, CompetingGainsGoToTheSolver) {
  // row 0 gains on both columns, row 1 only on column 0: the optimum moves row 0 to column 1
  const std::vector<double> cost = {-0.9, -0.8,  //
                                    -0.7, 0.0};
  EXPECT_EQ(AssignGainfulPairs(cost, 2, 2), (tracker::Assignment{{0, 1}, {1, 0}}));
}

TEST(FrameAssignment, NonMatchingGainsAreSortedByRowAndZeroGainPairsDropped) {
  const std::vector<double> cost = {0.0,  0.0, -0.5,  //
                                    -0.6, 0.0, 0.0,   //
                                    0.0,  0.0, 0.0};
  EXPECT_EQ(AssignGainfulPairs(cost, 3, 3), (tracker::Assignment{{0, 2}, {1, 0}}));
}

TEST(FrameAssignment, NanIsRejectedAsTheSolverRejectsIt) {
  const std::vector<double> cost = {std::nan(""), 0.0};
  EXPECT_THROW(AssignGainfulPairs(cost, 1, 2), InternalError);
}

}  // namespace
}  // namespace ldt::metrics
