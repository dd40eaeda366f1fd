#pragma once
// Optimal linear assignment (the "Hungarian" step of every tracker and of the evaluator).
// A port of SciPy's linear_sum_assignment (shortest augmenting path, Crouse 2016), so that ties
// resolve exactly as in TrackEval, which calls SciPy.
#include <limits>
#include <utility>
#include <vector>

namespace ldt::tracker {

/// One assigned pair: row index, column index.
using Assignment = std::vector<std::pair<int, int>>;

/// Minimum-cost assignment of a rows x cols cost matrix (row-major, size rows*cols). Every row is
/// assigned when rows <= cols, every column otherwise; pairs are sorted by row. Entries of +inf are
/// forbidden; if no complete assignment avoids them, returns an empty result and sets *feasible
/// (when given) to false. NaN or -inf entries are an ldt::InternalError.
Assignment SolveAssignment(const std::vector<double>& cost, int rows, int cols,
                           bool* feasible = nullptr);

/// Tracker-style matching: forbidden pairs are those with cost > max_cost. Finds the minimum-cost
/// assignment that maximises nothing in particular about forbidden pairs (they are replaced by a
/// large finite cost) and returns only the allowed pairs, sorted by row.
Assignment MatchBelowCost(const std::vector<double>& cost, int rows, int cols, double max_cost);

}  // namespace ldt::tracker
