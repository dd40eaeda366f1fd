#pragma once
// A walkability grid of a scene's floor plan and shortest paths on it (A*, 8-connected, then
// shortened by line of sight), so agents route around furniture and through doorways; the social
// forces handle the local avoidance.
#include <optional>
#include <vector>

#include "scenes/scene.h"
#include "sim/crowd/crowd_spec.h"

namespace ldt::sim {

/// A disc of the floor treated as free even if an obstacle covers it (a chair someone sits on).
struct FreeZone {
  double x = 0, y = 0, radius = 0;  // m
};

class NavGrid {
 public:
  /// Rasterizes `scene` at `cell_size` m over its bounds: a cell is blocked when its centre lies
  /// within `clearance` m of an obstacle footprint.
  NavGrid(const scenes::SceneDescription& scene, double cell_size, double clearance);

  /// True when (x, y) lies in the grid and its cell is free (or inside `zone`).
  bool IsFree(double x, double y, const std::optional<FreeZone>& zone = std::nullopt) const;

  /// True when every point of the segment is free (sampled at half a cell).
  bool LineOfSight(const FloorPoint& a, const FloorPoint& b,
                   const std::optional<FreeZone>& zone = std::nullopt) const;

  /// Corner points from `start` to `goal` (excluding start, ending with `goal`); a straight segment
  /// when the goal is in sight. A blocked start or goal is replaced by the nearest free cell for
  /// the search. Empty when the goal cannot be reached.
  std::vector<FloorPoint> FindPath(const FloorPoint& start, const FloorPoint& goal,
                                   const std::optional<FreeZone>& zone = std::nullopt) const;

  /// The centre of the free cell nearest to (x, y) (breadth-first search); (x, y) if none.
  FloorPoint NearestFree(double x, double y,
                         const std::optional<FreeZone>& zone = std::nullopt) const;

  double CellSize() const { return cell_size_; }

 private:
  int CellIndex(int cx, int cy) const { return cy * width_ + cx; }
  bool CellFree(int cx, int cy, const std::optional<FreeZone>& zone) const;
  bool ToCell(double x, double y, int* cx, int* cy) const;
  FloorPoint CellCentre(int cx, int cy) const;

  double min_x_ = 0, min_y_ = 0, cell_size_ = 0.2;
  int width_ = 0, height_ = 0;
  std::vector<unsigned char> blocked_;  // width_ * height_, row-major from (min_x_, min_y_)
};

}  // namespace ldt::sim
