#include "sim/crowd/neighbour_grid.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ldt::sim {

NeighbourGrid::NeighbourGrid(double min_x, double min_y, double max_x, double max_y,
                             double cell_size)
    : min_x_(min_x), min_y_(min_y), cell_size_(cell_size) {
  LDT_CHECK(cell_size > 0 && max_x >= min_x && max_y >= min_y, "bad neighbour grid");
  width_ = std::max(1, static_cast<int>(std::ceil((max_x - min_x) / cell_size)));
  height_ = std::max(1, static_cast<int>(std::ceil((max_y - min_y) / cell_size)));
  cell_start_.assign(static_cast<size_t>(width_) * height_ + 1, 0);
}

int NeighbourGrid::CellX(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - min_x_) / cell_size_)), 0, width_ - 1);
}

int NeighbourGrid::CellY(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - min_y_) / cell_size_)), 0, height_ - 1);
}

void NeighbourGrid::Build(const std::vector<double>& xs, const std::vector<double>& ys,
                          const std::vector<int>& active) {
  // counting sort of the active indices by cell
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  cell_of_.resize(active.size());
  for (size_t k = 0; k < active.size(); ++k) {
    const int i = active[k];
    cell_of_[k] = CellY(ys[i]) * width_ + CellX(xs[i]);
    ++cell_start_[cell_of_[k] + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  items_.resize(active.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t k = 0; k < active.size(); ++k) items_[fill[cell_of_[k]]++] = active[k];
}

}  // namespace ldt::sim
