#pragma once
// The per-timestep matching of CLEAR and HOTA: SciPy's assignment (tracker::SolveAssignment, as
// TrackEval calls it) restricted to the pairs that gain something, with a shortcut for the common
// timestep where no two pairs compete.
#include <vector>

#include "tracker/core/hungarian.h"

namespace ldt::metrics {

/// The pairs (row, column), sorted by row, that tracker::SolveAssignment(cost, rows, cols) assigns
/// at a strictly negative cost. `cost` is row-major rows x cols with every entry <= 0 (minus a
/// gain; -0.0 allowed). When the negative entries already form a matching (at most one per row and
/// one per column), every optimal assignment holds all of them, so they are returned without
/// running the solver; otherwise, or when an entry is NaN or infinite, the solver runs (and throws
/// as it does on such entries).
tracker::Assignment AssignGainfulPairs(const std::vector<double>& cost, int rows, int cols);

}  // namespace ldt::metrics
