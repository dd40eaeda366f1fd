#include "metrics/sparse_matching.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

#include "common/error.h"

namespace ldt::metrics {

namespace {

// The bipartite graph with costs c = W - w >= 0 (W the largest weight) in CSR form: per left node
// its (right, cost) pairs, then its private right node num_right + u at cost W.
struct CostGraph {
  int num_left = 0, num_right = 0;
  double max_weight = 0.0;
  std::vector<int> start;  // [left] -> first of its arcs; size num_left + 1
  std::vector<int> to;
  std::vector<double> cost;
};

CostGraph BuildCostGraph(int num_left, int num_right, const std::vector<WeightedEdge>& edges) {
  CostGraph g;
  g.num_left = num_left;
  g.num_right = num_right;
  for (const WeightedEdge& e : edges) {
    LDT_CHECK(e.left >= 0 && e.left < num_left && e.right >= 0 && e.right < num_right,
              "edge outside the graph");
    g.max_weight = std::max(g.max_weight, e.weight);
  }
  g.start.assign(static_cast<size_t>(num_left) + 1, 0);
  for (const WeightedEdge& e : edges)
    if (e.weight > 0.0) ++g.start[e.left + 1];
  for (int u = 0; u < num_left; ++u) g.start[u + 1] += g.start[u] + 1;
  g.to.resize(static_cast<size_t>(g.start[num_left]));
  g.cost.resize(g.to.size());
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (const WeightedEdge& e : edges) {
    if (e.weight <= 0.0) continue;
    g.to[fill[e.left]] = e.right;
    g.cost[fill[e.left]++] = g.max_weight - e.weight;
  }
  for (int u = 0; u < num_left; ++u) {
    g.to[fill[u]] = num_right + u;
    g.cost[fill[u]] = g.max_weight;
  }
  return g;
}

// Successive shortest augmenting paths (Dijkstra on reduced costs) from each left node in turn.
// Duals keep c(x, v) - y_left[x] - y_right[v] >= 0, with equality on matched edges; each search
// touches only what its alternating paths reach, and resets only that.
class AugmentingPaths {
 public:
  explicit AugmentingPaths(const CostGraph& g)
      : g_(g),
        num_right_all_(g.num_right + g.num_left),
        y_left_(g.num_left, 0.0),
        y_right_(num_right_all_, 0.0),
        left_of_right_(num_right_all_, -1),
        right_of_left_(g.num_left, -1),
        dist_right_(num_right_all_, kInf),
        dist_left_(g.num_left, kInf),
        via_left_(num_right_all_, -1),
        done_right_(num_right_all_, 0) {}

  /// Matches `root` (and re-matches the left nodes along its augmenting path).
  void Augment(int root) {
    touched_right_.clear();
    touched_left_.clear();
    heap_ = {};
    Scan(root, 0.0);
    int free_right = -1;
    double length = 0.0;
    while (!heap_.empty()) {
      const auto [d, v] = heap_.top();
      heap_.pop();
      if (done_right_[v] || d > dist_right_[v]) continue;
      done_right_[v] = 1;
      if (left_of_right_[v] < 0) {
        free_right = v;
        length = d;
        break;
      }
      Scan(left_of_right_[v], d);  // the matched edge has reduced cost 0
    }
    LDT_CHECK(free_right >= 0, "no augmenting path (the private node is always free)");
    // dual update keeps reduced costs >= 0 and makes the path tight
    for (int x : touched_left_)
      if (dist_left_[x] < length) y_left_[x] += length - dist_left_[x];
    for (int v : touched_right_)
      if (done_right_[v] && dist_right_[v] < length) y_right_[v] -= length - dist_right_[v];
    // augment along the path back to the root
    for (int v = free_right; v >= 0;) {
      const int x = via_left_[v];
      const int next = right_of_left_[x];
      right_of_left_[x] = v;
      left_of_right_[v] = x;
      v = x == root ? -1 : next;
    }
    for (int v : touched_right_) {
      dist_right_[v] = kInf;
      done_right_[v] = 0;
    }
    for (int x : touched_left_) dist_left_[x] = kInf;
  }

  /// The right node of left node u (>= num_right: its private node, i.e. unmatched).
  int RightOf(int u) const { return right_of_left_[u]; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  using Item = std::pair<double, int>;  // (distance, right node)

  // relax the edges of left node x, reached at distance dx
  void Scan(int x, double dx) {
    dist_left_[x] = dx;
    touched_left_.push_back(x);
    for (int k = g_.start[x]; k < g_.start[x + 1]; ++k) {
      const int v = g_.to[k];
      if (done_right_[v]) continue;
      const double d = dx + g_.cost[k] - y_left_[x] - y_right_[v];
      if (d < dist_right_[v]) {
        if (dist_right_[v] == kInf) touched_right_.push_back(v);
        dist_right_[v] = d;
        via_left_[v] = x;
        heap_.emplace(d, v);
      }
    }
  }

  const CostGraph& g_;
  int num_right_all_;
  std::vector<double> y_left_, y_right_;
  std::vector<int> left_of_right_, right_of_left_;
  std::vector<double> dist_right_, dist_left_;
  std::vector<int> via_left_;  // the left node a right node was reached from
  std::vector<char> done_right_;
  std::vector<int> touched_right_, touched_left_;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap_;
};

}  // namespace

SparseMatching MaxWeightMatching(int num_left, int num_right,
                                 const std::vector<WeightedEdge>& edges) {
  LDT_CHECK(num_left >= 0 && num_right >= 0, "negative node count");
  const CostGraph g = BuildCostGraph(num_left, num_right, edges);
  AugmentingPaths paths(g);
  for (int root = 0; root < num_left; ++root) paths.Augment(root);

  SparseMatching result;
  result.right_of_left.assign(num_left, -1);
  // the weight of each placed pair, read back from the edge list (the largest parallel edge)
  for (int u = 0; u < num_left; ++u) {
    const int v = paths.RightOf(u);
    if (v >= num_right) continue;  // stayed on its private node: unmatched
    result.right_of_left[u] = v;
    double w = 0.0;
    for (int k = g.start[u]; k < g.start[u + 1]; ++k)
      if (g.to[k] == v) w = std::max(w, g.max_weight - g.cost[k]);
    result.total_weight += w;
  }
  return result;
}

}  // namespace ldt::metrics
