// The furniture room: a 10 m x 8 m room with two meeting tables and their chairs, a free-standing
// whiteboard, shelves and plants: furniture that hides people's legs, bodies or heads. A doorway in
// the west wall, a window in the north wall. Chair placement is jittered from the seed.
#include <cmath>

#include "common/math_constants.h"
#include "scenes/furniture.h"
#include "scenes/scene_library.h"

namespace ldt::scenes {
namespace {

constexpr double kHalfX = 5.0, kHalfY = 4.0;  // m, inner half sizes
constexpr double kWallHeight = 3.0, kThickness = 0.2;

// a meeting table with two chairs on each long side, chairs jittered from the scene's seed
void AddMeetingTable(SceneBuilder& b, double x, double y) {
  AddTable(b, x, y, 0.0, 1.8, 0.9, 0.74, material::kWood);
  for (double side : {-1.0, 1.0}) {
    for (double dx : {-0.45, 0.45}) {
      const double jx = b.Uniform(-0.06, 0.06), jy = b.Uniform(0.0, 0.12),
                   jyaw = b.Uniform(-0.2, 0.2);
      AddChair(b, x + dx + jx, y + side * (0.72 + jy), -side * kPi / 2 + jyaw,
               side > 0 ? material::kFabricBlue : material::kFabricRed);
    }
  }
}

}  // namespace

SceneDescription BuildFurnitureRoomScene(const SceneOptions& options) {
  SceneBuilder b("furniture_room", options);
  b.AddStandardMaterials();
  const double cx = kHalfX + kThickness / 2, cy = kHalfY + kThickness / 2;
  const double ex = cx + kThickness / 2, ey = cy + kThickness / 2;
  // walls: a 1.4 m doorway in the west wall around y = 0
  b.AddRoomWithWestDoor(cx, cy, ex, ey, 0.7, kThickness, kWallHeight, material::kWallWarm);
  b.AddFloor(-kHalfX, -kHalfY, kHalfX, kHalfY, material::kCarpet);
  b.AddCeiling(-kHalfX, -kHalfY, kHalfX, kHalfY, kWallHeight, material::kCeiling);

  // furniture
  AddMeetingTable(b, -1.6, 1.4);
  AddMeetingTable(b, 1.6, -1.2);
  AddWhiteboard(b, 2.6, 2.4, -0.35, 1.8);
  AddShelf(b, kHalfX - 0.22, 1.2, kPi / 2, 1.6, 0.4, 2.0, 4);
  AddShelf(b, -2.8, -2.5, 0.0, 1.8, 0.45, 1.5, 3);
  AddPlant(b, -4.5, 3.5);
  AddPlant(b, 4.5, -3.5);

  // a window in the north wall (an emissive pane) with a daylight source
  b.AddBox(b.NextName("window"), -0.5, kHalfY - 0.01, 1.7, 1.5, 0.01, 0.7, 0.0, material::kWindow);
  // daylight is slightly blue
  b.AddDaylight("scene_light_window", {-0.5, kHalfY - 0.3, 2.4}, {0.0, -0.6, -0.8}, 0.25, 0.3,
                0.05);

  // ceiling lights on a 3 x 2 grid
  for (double x : {-3.0, 0.0, 3.0}) {
    for (double y : {-2.0, 2.0}) b.AddCeilingLight(x, y, kWallHeight, 0.32, true);
  }

  b.AddFillLight(0.12, 0.2);

  b.AddRegion("spawn_door", -4.8, -0.6, -4.0, 0.6);
  b.AddRegion("goal_door", -4.9, -0.5, -4.3, 0.5);
  b.AddRegion("spawn_west", -4.6, -3.6, -4.0, -1.4);
  b.AddRegion("goal_west", -4.6, -3.6, -4.0, -1.4);
  b.AddRegion("spawn_east", 3.0, -3.4, 4.0, -2.4);
  b.AddRegion("goal_east", 3.0, -3.4, 4.0, -2.4);
  b.AddRegion("center", -0.6, -0.3, 0.6, 0.3);
  b.AddRegion("near_board", 1.9, 0.9, 3.1, 1.6);
  b.AddRegion("near_shelf", 3.6, 0.5, 4.2, 1.9);
  return b.Finish();
}

}  // namespace ldt::scenes
