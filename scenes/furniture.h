#pragma once
// Furniture pieces built from box / cylinder geoms, each recording its floor footprint (an
// obstacle for the crowd) and, for chairs and benches, a Seat. Positions are the object's floor
// centre (m), `yaw` its heading about +z (rad). Geom names: scene_<kind>_<n>_<part>.
#include "scenes/mjcf_shapes.h"

namespace ldt::scenes {

/// A rectangular table (top + 4 legs, 5 geoms), length along its own x. Returns the obstacle index.
int AddTable(SceneBuilder& b, double x, double y, double yaw, double length, double width,
             double height, const std::string& material);

/// A round table (top + pedestal, 2 geoms), radius and height in metres.
int AddRoundTable(SceneBuilder& b, double x, double y, double radius, double height,
                  const std::string& material);

/// An office chair (seat, back, post, base: 4 geoms) facing `yaw` (the seated person looks that
/// way); records a Seat. Returns the seat index.
int AddChair(SceneBuilder& b, double x, double y, double yaw, const std::string& fabric);

/// A bench (seat + 2 legs, 3 geoms) of `length` along its own x; a seated person faces the
/// bench's own +y axis (yaw + pi/2). Records `seats` seats spread along it.
void AddBench(SceneBuilder& b, double x, double y, double yaw, double length, int seats);

/// A free-standing whiteboard on two legs (board from 0.8 m to 2.0 m, 3 geoms), width in metres.
void AddWhiteboard(SceneBuilder& b, double x, double y, double yaw, double width);

/// A shelf unit (carcass + `levels` shelf boards as lighter boxes), footprint length x depth.
void AddShelf(SceneBuilder& b, double x, double y, double yaw, double length, double depth,
              double height, int levels);

/// An office desk (top + 2 side panels, 3 geoms).
int AddDesk(SceneBuilder& b, double x, double y, double yaw, double length, double depth);

/// A partition panel (1 geom) of `length` and `height`, 5 cm thick.
void AddPartition(SceneBuilder& b, double x, double y, double yaw, double length, double height);

/// A monitor on a stand (screen + stand, 2 geoms) standing on a surface at `surface_z`, screen
/// facing `yaw`.
void AddMonitor(SceneBuilder& b, double x, double y, double surface_z, double yaw);

/// An open laptop (base + screen, 2 geoms) on a surface at `surface_z`, the user facing `yaw`'s
/// opposite: the screen faces `yaw`.
void AddLaptop(SceneBuilder& b, double x, double y, double surface_z, double yaw);

/// A potted plant (pot cylinder + foliage cylinder, 2 geoms), an obstacle.
void AddPlant(SceneBuilder& b, double x, double y);

/// A square pillar floor to ceiling (1 geom), an obstacle of kind "pillar".
void AddPillar(SceneBuilder& b, double x, double y, double half_size, double height);

/// A door leaf drawn on a wall surface (visual only; the wall is the obstacle). (x, y) is the
/// door's centre on the wall face, `yaw` the wall's direction.
void AddDoorLeaf(SceneBuilder& b, double x, double y, double yaw, double width);

}  // namespace ldt::scenes
