#pragma once
// Maximum-weight bipartite matching on a sparse graph: what TrackEval's Identity metric solves
// with a dense (G + T)^2 Hungarian, computed in O(matched side x edges reached) time and
// O(nodes + edges) memory.
#include <cstdint>
#include <vector>

namespace ldt::metrics {

/// One edge of the bipartite graph: left node, right node, weight (> 0; edges with weight <= 0
/// never improve a matching and are ignored).
struct WeightedEdge {
  int left = 0;
  int right = 0;
  double weight = 0.0;
};

/// Result: right node of each left node (-1: unmatched) and the total weight.
struct SparseMatching {
  std::vector<int> right_of_left;
  double total_weight = 0.0;
};

/// An optimal matching of `num_left` x `num_right` nodes that maximises the summed weight (not
/// the number of pairs). Exact: successive shortest paths with Dijkstra on reduced costs, each
/// left node also owning a private "stay unmatched" edge, so every left node is placed once and
/// each search only visits the part of the graph its alternating paths reach. Integer weights
/// (Identity's co-occurrence counts) give an exact total.
SparseMatching MaxWeightMatching(int num_left, int num_right,
                                 const std::vector<WeightedEdge>& edges);

}  // namespace ldt::metrics
