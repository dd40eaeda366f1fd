#include "sim/crowd/nav_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>

#include "common/error.h"
#include "sim/crowd/floor_geometry.h"

namespace ldt::sim {

NavGrid::NavGrid(const scenes::SceneDescription& scene, double cell_size, double clearance)
    : min_x_(scene.bounds.min_x), min_y_(scene.bounds.min_y), cell_size_(cell_size) {
  LDT_CHECK(cell_size > 0, "cell size " << cell_size);
  width_ = std::max(1, static_cast<int>(std::ceil((scene.bounds.max_x - min_x_) / cell_size)));
  height_ = std::max(1, static_cast<int>(std::ceil((scene.bounds.max_y - min_y_) / cell_size)));
  blocked_.assign(static_cast<size_t>(width_) * height_, 0);
  // mark cells near each obstacle, visiting only the cells of its inflated bounding box
  for (const scenes::Footprint& f : scene.obstacles) {
    const double reach = std::hypot(f.half_length, f.half_width) + clearance;
    const int x0 =
        std::max(0, static_cast<int>(std::floor((f.center_x - reach - min_x_) / cell_size)));
    const int x1 = std::min(
        width_ - 1, static_cast<int>(std::floor((f.center_x + reach - min_x_) / cell_size)));
    const int y0 =
        std::max(0, static_cast<int>(std::floor((f.center_y - reach - min_y_) / cell_size)));
    const int y1 = std::min(
        height_ - 1, static_cast<int>(std::floor((f.center_y + reach - min_y_) / cell_size)));
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        const FloorPoint c = CellCentre(cx, cy);
        if (DistanceToFootprint(f, c.x, c.y) < clearance) blocked_[CellIndex(cx, cy)] = 1;
      }
    }
  }
}

FloorPoint NavGrid::CellCentre(int cx, int cy) const {
  return FloorPoint{min_x_ + (cx + 0.5) * cell_size_, min_y_ + (cy + 0.5) * cell_size_};
}

bool NavGrid::ToCell(double x, double y, int* cx, int* cy) const {
  *cx = static_cast<int>(std::floor((x - min_x_) / cell_size_));
  *cy = static_cast<int>(std::floor((y - min_y_) / cell_size_));
  return *cx >= 0 && *cy >= 0 && *cx < width_ && *cy < height_;
}

bool NavGrid::CellFree(int cx, int cy, const std::optional<FreeZone>& zone) const {
  if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return false;
  if (!blocked_[CellIndex(cx, cy)]) return true;
  if (!zone) return false;
  const FloorPoint c = CellCentre(cx, cy);
  return std::hypot(c.x - zone->x, c.y - zone->y) <= zone->radius;
}

bool NavGrid::IsFree(double x, double y, const std::optional<FreeZone>& zone) const {
  int cx, cy;
  if (!ToCell(x, y, &cx, &cy)) return false;
  return CellFree(cx, cy, zone);
}

bool NavGrid::LineOfSight(const FloorPoint& a, const FloorPoint& b,
                          const std::optional<FreeZone>& zone) const {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * cell_size_))));
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    if (!IsFree(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), zone)) return false;
  }
  return true;
}

FloorPoint NavGrid::NearestFree(double x, double y, const std::optional<FreeZone>& zone) const {
  int cx, cy;
  if (!ToCell(x, y, &cx, &cy)) {
    cx = std::clamp(cx, 0, width_ - 1);
    cy = std::clamp(cy, 0, height_ - 1);
  }
  if (CellFree(cx, cy, zone)) return FloorPoint{x, y};
  std::vector<unsigned char> seen(blocked_.size(), 0);
  std::deque<std::pair<int, int>> queue{{cx, cy}};
  seen[CellIndex(cx, cy)] = 1;
  while (!queue.empty()) {
    const auto [qx, qy] = queue.front();
    queue.pop_front();
    if (CellFree(qx, qy, zone)) return CellCentre(qx, qy);
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = qx + dx, ny = qy + dy;
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_ || seen[CellIndex(nx, ny)]) continue;
      seen[CellIndex(nx, ny)] = 1;
      queue.emplace_back(nx, ny);
    }
  }
  return FloorPoint{x, y};
}

std::vector<FloorPoint> NavGrid::FindPath(const FloorPoint& start, const FloorPoint& goal,
                                          const std::optional<FreeZone>& zone) const {
  if (LineOfSight(start, goal, zone)) return {goal};
  const FloorPoint s = NearestFree(start.x, start.y, zone);
  const FloorPoint g = NearestFree(goal.x, goal.y, zone);
  int sx, sy, gx, gy;
  ToCell(s.x, s.y, &sx, &sy);
  ToCell(g.x, g.y, &gx, &gy);
  sx = std::clamp(sx, 0, width_ - 1);
  sy = std::clamp(sy, 0, height_ - 1);
  gx = std::clamp(gx, 0, width_ - 1);
  gy = std::clamp(gy, 0, height_ - 1);

  // A* over 8-connected cells with the octile distance as heuristic
  const size_t n = blocked_.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<unsigned char> closed(n, 0);
  auto heuristic = [&](int cx, int cy) {
    const double dx = std::abs(cx - gx), dy = std::abs(cy - gy);
    return (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy)) * cell_size_;
  };
  using Entry = std::pair<double, int>;  // (f = cost + heuristic, cell); ties by cell index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int start_index = CellIndex(sx, sy), goal_index = CellIndex(gx, gy);
  cost[start_index] = 0;
  open.emplace(heuristic(sx, sy), start_index);
  while (!open.empty()) {
    const int current = open.top().second;
    open.pop();
    if (closed[current]) continue;
    closed[current] = 1;
    if (current == goal_index) break;
    const int cx = current % width_, cy = current / width_;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (!CellFree(nx, ny, zone)) continue;
        // no corner cutting past a blocked cell
        if (dx != 0 && dy != 0 && (!CellFree(cx + dx, cy, zone) || !CellFree(cx, cy + dy, zone)))
          continue;
        const int next = CellIndex(nx, ny);
        const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * cell_size_;
        if (cost[current] + step < cost[next]) {
          cost[next] = cost[current] + step;
          parent[next] = current;
          open.emplace(cost[next] + heuristic(nx, ny), next);
        }
      }
    }
  }
  if (!closed[goal_index]) return {};

  // the cell chain from start to goal, then keep only the corners needed for line of sight
  std::vector<FloorPoint> cells;
  for (int c = goal_index; c != -1; c = parent[c])
    cells.push_back(CellCentre(c % width_, c / width_));
  std::reverse(cells.begin(), cells.end());
  cells.back() = goal;
  std::vector<FloorPoint> path;
  FloorPoint from = start;
  size_t i = 0;
  while (i < cells.size()) {
    size_t farthest = i;
    for (size_t j = cells.size(); j-- > i;) {
      if (LineOfSight(from, cells[j], zone)) {
        farthest = j;
        break;
      }
    }
    path.push_back(cells[farthest]);
    from = cells[farthest];
    i = farthest + 1;
  }
  return path;
}

}  // namespace ldt::sim
