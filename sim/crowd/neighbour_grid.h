#pragma once
// A uniform bucket grid over the floor for neighbour queries: rebuilt every step in O(N)
// (counting sort by cell), each query visits the 3 x 3 cells around a point, so a crowd step
// costs O(N * local density) instead of O(N^2).
#include <vector>

namespace ldt::sim {

class NeighbourGrid {
 public:
  /// A grid over [min_x, max_x] x [min_y, max_y] (m) with square cells of `cell_size` m (set it
  /// to the interaction cut-off); points outside are clamped into the border cells.
  NeighbourGrid(double min_x, double min_y, double max_x, double max_y, double cell_size);

  /// Rebuilds the buckets from points (xs[i], ys[i]) for the indices in `active`.
  void Build(const std::vector<double>& xs, const std::vector<double>& ys,
             const std::vector<int>& active);

  /// Calls visit(j) for every built index j in the 3 x 3 cells around (x, y) (this includes
  /// indices farther than the cell size: callers test the distance).
  template <typename Visit>
  void ForEachNear(double x, double y, Visit&& visit) const {
    const int cx = CellX(x), cy = CellY(y);
    for (int ny = cy - 1; ny <= cy + 1; ++ny) {
      if (ny < 0 || ny >= height_) continue;
      for (int nx = cx - 1; nx <= cx + 1; ++nx) {
        if (nx < 0 || nx >= width_) continue;
        const int cell = ny * width_ + nx;
        for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) visit(items_[k]);
      }
    }
  }

 private:
  int CellX(double x) const;
  int CellY(double y) const;

  double min_x_, min_y_, cell_size_;
  int width_, height_;
  std::vector<int> cell_start_;  // (cells + 1) offsets into items_
  std::vector<int> items_;       // indices sorted by cell
  std::vector<int> cell_of_;     // scratch: cell of each active entry
};

}  // namespace ldt::sim
