#include "tracker/core/hungarian.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.h"

namespace ldt::tracker {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// one shortest augmenting path from free row `i` (SciPy rectangular_lsap.cpp: augmenting_path)
int AugmentingPath(int nc, const std::vector<double>& cost, std::vector<double>& u,
                   std::vector<double>& v, std::vector<int>& path, std::vector<int>& row4col,
                   std::vector<double>& shortest, int i, std::vector<char>& sr,
                   std::vector<char>& sc, std::vector<int>& remaining, double* min_val_out) {
  double min_val = 0.0;
  int num_remaining = nc;
  for (int it = 0; it < nc; ++it) remaining[it] = nc - it - 1;
  std::fill(sr.begin(), sr.end(), 0);
  std::fill(sc.begin(), sc.end(), 0);
  std::fill(shortest.begin(), shortest.end(), kInf);
  int sink = -1;
  while (sink == -1) {
    int index = -1;
    double lowest = kInf;
    sr[i] = 1;
    for (int it = 0; it < num_remaining; ++it) {
      const int j = remaining[it];
      const double r = min_val + cost[static_cast<size_t>(i) * nc + j] - u[i] - v[j];
      if (r < shortest[j]) {
        path[j] = i;
        shortest[j] = r;
      }
      if (shortest[j] < lowest || (shortest[j] == lowest && row4col[j] == -1)) {
        lowest = shortest[j];
        index = it;
      }
    }
    min_val = lowest;
    if (min_val == kInf) return -1;  // infeasible
    const int j = remaining[index];
    if (row4col[j] == -1) {
      sink = j;
    } else {
      i = row4col[j];
    }
    sc[j] = 1;
    remaining[index] = remaining[--num_remaining];
  }
  *min_val_out = min_val;
  return sink;
}

}  // namespace

Assignment SolveAssignment(const std::vector<double>& cost_in, int rows, int cols, bool* feasible) {
  LDT_CHECK(rows >= 0 && cols >= 0, "negative matrix size");
  LDT_CHECK(cost_in.size() == static_cast<size_t>(rows) * cols, "cost size != rows*cols");
  if (feasible) *feasible = true;
  if (rows == 0 || cols == 0) return {};
  for (double c : cost_in) LDT_CHECK(!std::isnan(c) && c != -kInf, "NaN or -inf in cost matrix");

  // work on a matrix with nr <= nc (transpose when wider than tall)
  const bool transpose = cols < rows;
  int nr = rows, nc = cols;
  std::vector<double> cost;
  if (transpose) {
    cost.resize(cost_in.size());
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        cost[static_cast<size_t>(j) * rows + i] = cost_in[i * cols + j];
    std::swap(nr, nc);
  } else {
    cost = cost_in;
  }

  std::vector<double> u(nr, 0.0), v(nc, 0.0), shortest(nc);
  std::vector<int> path(nc, -1), col4row(nr, -1), row4col(nc, -1), remaining(nc);
  std::vector<char> sr(nr), sc(nc);
  for (int cur_row = 0; cur_row < nr; ++cur_row) {
    double min_val = 0.0;
    const int sink = AugmentingPath(nc, cost, u, v, path, row4col, shortest, cur_row, sr, sc,
                                    remaining, &min_val);
    if (sink < 0) {
      if (feasible) *feasible = false;
      return {};
    }
    // update dual variables
    u[cur_row] += min_val;
    for (int i = 0; i < nr; ++i)
      if (sr[i] && i != cur_row) u[i] += min_val - shortest[col4row[i]];
    for (int j = 0; j < nc; ++j)
      if (sc[j]) v[j] -= min_val - shortest[j];
    // augment the previous solution along the path
    int j = sink;
    while (true) {
      const int i = path[j];
      row4col[j] = i;
      std::swap(col4row[i], j);
      if (i == cur_row) break;
    }
  }

  Assignment out;
  out.reserve(nr);
  if (transpose) {
    // SciPy returns pairs ordered by the original row index
    std::vector<int> order(nr);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return col4row[a] < col4row[b]; });
    for (int k : order) out.emplace_back(col4row[k], k);
  } else {
    for (int i = 0; i < nr; ++i) out.emplace_back(i, col4row[i]);
  }
  return out;
}

Assignment MatchBelowCost(const std::vector<double>& cost, int rows, int cols, double max_cost) {
  // forbidden entries become a cost larger than any allowed assignment can reach
  double largest = 0.0;
  for (double c : cost)
    if (c <= max_cost) largest = std::max(largest, std::fabs(c));
  const double big = (largest + 1.0) * (std::min(rows, cols) + 1) + std::fabs(max_cost) + 1.0;
  std::vector<double> finite(cost.size());
  for (size_t k = 0; k < cost.size(); ++k) finite[k] = cost[k] <= max_cost ? cost[k] : big;
  Assignment all = SolveAssignment(finite, rows, cols);
  Assignment kept;
  for (const auto& [r, c] : all)
    if (cost[static_cast<size_t>(r) * cols + c] <= max_cost) kept.emplace_back(r, c);
  return kept;
}

}  // namespace ldt::tracker
