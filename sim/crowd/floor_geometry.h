#pragma once
// Floor-plane geometry the crowd model needs: nearest points on footprint rectangles.
#include "scenes/scene.h"

namespace ldt::sim {

/// The point of footprint `f` (a filled oriented rectangle) nearest to (x, y), world metres.
/// Inside the rectangle the point itself is returned.
void NearestPointOnFootprint(const scenes::Footprint& f, double x, double y, double* nearest_x,
                             double* nearest_y);

/// Distance (m) from (x, y) to footprint `f`; 0 inside it.
double DistanceToFootprint(const scenes::Footprint& f, double x, double y);

/// Signed distance (m) from (x, y) to the boundary of `f`: negative inside (minus the depth to the
/// nearest edge), positive outside.
double SignedDistanceToFootprint(const scenes::Footprint& f, double x, double y);

/// The outward unit normal at the boundary point of `f` nearest to (x, y) (for points inside,
/// the direction to the nearest edge); written to (nx, ny).
void FootprintOutwardNormal(const scenes::Footprint& f, double x, double y, double* nx, double* ny);

}  // namespace ldt::sim
