#include "sim/crowd/floor_geometry.h"

#include <algorithm>
#include <cmath>

namespace ldt::sim {
namespace {

// (x, y) in the footprint's own frame
void ToLocal(const scenes::Footprint& f, double x, double y, double* lx, double* ly) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  const double dx = x - f.center_x, dy = y - f.center_y;
  *lx = c * dx + s * dy;
  *ly = -s * dx + c * dy;
}

void ToWorld(const scenes::Footprint& f, double lx, double ly, double* x, double* y) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  *x = f.center_x + c * lx - s * ly;
  *y = f.center_y + s * lx + c * ly;
}

}  // namespace

void NearestPointOnFootprint(const scenes::Footprint& f, double x, double y, double* nearest_x,
                             double* nearest_y) {
  double lx, ly;
  ToLocal(f, x, y, &lx, &ly);
  lx = std::clamp(lx, -f.half_length, f.half_length);
  ly = std::clamp(ly, -f.half_width, f.half_width);
  ToWorld(f, lx, ly, nearest_x, nearest_y);
}

double DistanceToFootprint(const scenes::Footprint& f, double x, double y) {
  double lx, ly;
  ToLocal(f, x, y, &lx, &ly);
  const double dx = std::max(std::abs(lx) - f.half_length, 0.0);
  const double dy = std::max(std::abs(ly) - f.half_width, 0.0);
  return std::hypot(dx, dy);
}

double SignedDistanceToFootprint(const scenes::Footprint& f, double x, double y) {
  double lx, ly;
  ToLocal(f, x, y, &lx, &ly);
  const double dx = std::abs(lx) - f.half_length, dy = std::abs(ly) - f.half_width;
  if (dx <= 0 && dy <= 0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

void FootprintOutwardNormal(const scenes::Footprint& f, double x, double y, double* nx,
                            double* ny) {
  double lx, ly;
  ToLocal(f, x, y, &lx, &ly);
  const double dx = std::abs(lx) - f.half_length, dy = std::abs(ly) - f.half_width;
  double local_nx = 0, local_ny = 0;
  if (dx <= 0 && dy <= 0) {
    // inside: leave through the nearest edge
    if (dx > dy)
      local_nx = lx >= 0 ? 1 : -1;
    else
      local_ny = ly >= 0 ? 1 : -1;
  } else {
    local_nx = dx > 0 ? (lx >= 0 ? dx : -dx) : 0.0;
    local_ny = dy > 0 ? (ly >= 0 ? dy : -dy) : 0.0;
    const double norm = std::hypot(local_nx, local_ny);
    local_nx /= norm;
    local_ny /= norm;
  }
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  *nx = c * local_nx - s * local_ny;
  *ny = s * local_nx + c * local_ny;
}

}  // namespace ldt::sim
