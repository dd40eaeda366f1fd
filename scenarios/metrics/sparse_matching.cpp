#include "scenarios/metrics/sparse_matching.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

#include "common/error.h"

namespace ldt::metrics {

SparseMatching MaxWeightMatching(int num_left, int num_right, const std::vector<WeightedEdge>& edges) {
  LDT_CHECK(num_left >= 0 && num_right >= 0, "negative node count");
  // costs c = W - w >= 0 for real edges; left node u's private right node num_right + u costs W
  double max_weight = 0.0;
  for (const WeightedEdge& e : edges) {
    LDT_CHECK(e.left >= 0 && e.left < num_left && e.right >= 0 && e.right < num_right,
              "edge outside the graph");
    max_weight = std::max(max_weight, e.weight);
  }
  // adjacency in CSR form: per left node its (right, cost) pairs, the private node last
  std::vector<int> start(static_cast<size_t>(num_left) + 1, 0);
  for (const WeightedEdge& e : edges)
    if (e.weight > 0.0) ++start[e.left + 1];
  for (int u = 0; u < num_left; ++u) start[u + 1] += start[u] + 1;
  std::vector<int> to(static_cast<size_t>(start[num_left]));
  std::vector<double> cost(to.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const WeightedEdge& e : edges) {
      if (e.weight <= 0.0) continue;
      to[fill[e.left]] = e.right;
      cost[fill[e.left]++] = max_weight - e.weight;
    }
    for (int u = 0; u < num_left; ++u) {
      to[fill[u]] = num_right + u;
      cost[fill[u]] = max_weight;
    }
  }
  const int R = num_right + num_left;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // duals: c(x, v) - y_left[x] - y_right[v] >= 0, = 0 on matched edges
  std::vector<double> y_left(num_left, 0.0), y_right(R, 0.0);
  std::vector<int> left_of_right(R, -1), right_of_left(num_left, -1);
  std::vector<double> dist_right(R, kInf), dist_left(num_left, kInf);
  std::vector<int> via_left(R, -1);  // the left node a right node was reached from
  std::vector<int> touched_right, touched_left;
  using Item = std::pair<double, int>;  // (distance, right node)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  std::vector<char> done_right(R, 0);

  for (int root = 0; root < num_left; ++root) {
    touched_right.clear();
    touched_left.clear();
    heap = {};
    auto scan = [&](int x, double dx) {  // relax the edges of left node x, reached at distance dx
      dist_left[x] = dx;
      touched_left.push_back(x);
      for (int k = start[x]; k < start[x + 1]; ++k) {
        const int v = to[k];
        if (done_right[v]) continue;
        const double d = dx + cost[k] - y_left[x] - y_right[v];
        if (d < dist_right[v]) {
          if (dist_right[v] == kInf) touched_right.push_back(v);
          dist_right[v] = d;
          via_left[v] = x;
          heap.emplace(d, v);
        }
      }
    };
    scan(root, 0.0);
    int free_right = -1;
    double length = 0.0;
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (done_right[v] || d > dist_right[v]) continue;
      done_right[v] = 1;
      if (left_of_right[v] < 0) {
        free_right = v;
        length = d;
        break;
      }
      scan(left_of_right[v], d);  // the matched edge has reduced cost 0
    }
    LDT_CHECK(free_right >= 0, "no augmenting path (the private node is always free)");
    // dual update keeps reduced costs >= 0 and makes the path tight
    for (int x : touched_left)
      if (dist_left[x] < length) y_left[x] += length - dist_left[x];
    for (int v : touched_right)
      if (done_right[v] && dist_right[v] < length) y_right[v] -= length - dist_right[v];
    // augment along the path back to the root
    for (int v = free_right; v >= 0;) {
      const int x = via_left[v];
      const int next = right_of_left[x];
      right_of_left[x] = v;
      left_of_right[v] = x;
      v = x == root ? -1 : next;
    }
    for (int v : touched_right) {
      dist_right[v] = kInf;
      done_right[v] = 0;
    }
    for (int x : touched_left) dist_left[x] = kInf;
  }

  SparseMatching result;
  result.right_of_left.assign(num_left, -1);
  // the weight of each placed pair, read back from the edge list (the largest parallel edge)
  for (int u = 0; u < num_left; ++u) {
    const int v = right_of_left[u];
    if (v >= num_right) continue;  // stayed on its private node: unmatched
    result.right_of_left[u] = v;
    double w = 0.0;
    for (int k = start[u]; k < start[u + 1]; ++k)
      if (to[k] == v) w = std::max(w, max_weight - cost[k]);
    result.total_weight += w;
  }
  return result;
}

}  // namespace ldt::metrics
