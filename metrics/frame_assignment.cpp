#include "metrics/frame_assignment.h"

#include <cmath>

namespace ldt::metrics {

tracker::Assignment AssignGainfulPairs(const std::vector<double>& cost, int rows, int cols) {
  // the negative entries, if they form a matching of finite, non-positive costs
  tracker::Assignment gainful;
  std::vector<char> column_taken(static_cast<size_t>(cols), 0);
  bool is_matching = true;
  for (int i = 0; i < rows && is_matching; ++i) {
    int row_gains = 0;
    for (int j = 0; j < cols; ++j) {
      const double c = cost[static_cast<size_t>(i) * cols + j];
      if (!std::isfinite(c) || c > 0.0) {
        is_matching = false;  // the solver's rules apply (it rejects NaN and -inf)
        break;
      }
      if (c < 0.0) {
        if (++row_gains > 1 || column_taken[j]) {
          is_matching = false;
          break;
        }
        column_taken[j] = 1;
        gainful.emplace_back(i, j);
      }
    }
  }
  if (is_matching) return gainful;

  gainful.clear();
  for (const auto& [i, j] : tracker::SolveAssignment(cost, rows, cols))
    if (cost[static_cast<size_t>(i) * cols + j] < 0.0) gainful.emplace_back(i, j);
  return gainful;
}

}  // namespace ldt::metrics
