// The office: a 12 m x 10 m open-plan office (x in [-6, 6], y in [-5, 5]) with two pods of four
// partitioned desks (monitor and chair each), a meeting table, shelves, plants and a window wall
// on the north side; door in the west wall. Chairs are jittered from the seed.
#include <cmath>

#include "common/math_constants.h"
#include "scenes/furniture.h"
#include "scenes/scene_library.h"

namespace ldt::scenes {
namespace {

constexpr double kT = 0.2;
constexpr double kHeight = 3.0;

// four desks back to back around (x, y): a long partition along x between the two rows and a
// short one along y between left and right
void AddDeskPod(SceneBuilder& b, double x, double y) {
  AddPartition(b, x, y, 0.0, 3.0, 1.35);
  AddPartition(b, x, y + 0.36, kPi / 2, 0.7, 1.2);
  AddPartition(b, x, y - 0.36, kPi / 2, 0.7, 1.2);
  for (double side : {-1.0, 1.0}) {
    for (double dx : {-0.75, 0.75}) {
      const double desk_y = y + side * 0.38;
      AddDesk(b, x + dx, desk_y, 0.0, 1.4, 0.7);
      // the monitor at the partition edge faces the worker, who faces the partition
      AddMonitor(b, x + dx, y + side * 0.12, 0.74, side > 0 ? kPi / 2 : -kPi / 2);
      AddChair(b, x + dx + b.Uniform(-0.1, 0.1), y + side * (1.02 + b.Uniform(0.0, 0.15)),
               (side > 0 ? -kPi / 2 : kPi / 2) + b.Uniform(-0.3, 0.3), material::kFabricBlue);
    }
  }
}

}  // namespace

SceneDescription BuildOfficeScene(const SceneOptions& options) {
  SceneBuilder b("office", options);
  b.AddStandardMaterials();
  b.AddRoomWithWestDoor(6.1, 5.1, 6.2, 5.2, 0.7, kT, kHeight, material::kWallGrey);
  b.AddFloor(-6.0, -5.0, 6.0, 5.0, material::kCarpet);
  b.AddCeiling(-6.0, -5.0, 6.0, 5.0, kHeight, material::kCeiling);
  // window band on the north wall
  b.AddBox(b.NextName("window"), 0.0, 4.99, 1.8, 4.5, 0.01, 0.7, 0.0, material::kWindow);

  AddDeskPod(b, -2.6, 2.0);
  AddDeskPod(b, 2.6, 2.0);
  // meeting corner: table with four chairs
  AddTable(b, 2.8, -2.9, 0.0, 1.6, 0.9, 0.74, material::kWood);
  for (double side : {-1.0, 1.0}) {
    for (double dx : {-0.4, 0.4}) {
      AddChair(b, 2.8 + dx + b.Uniform(-0.05, 0.05), -2.9 + side * (0.72 + b.Uniform(0.0, 0.1)),
               -side * kPi / 2 + b.Uniform(-0.2, 0.2), material::kFabricRed);
    }
  }
  AddShelf(b, -3.5, -4.75, 0.0, 2.0, 0.4, 1.9, 4);
  AddShelf(b, -5.78, -3.0, kPi / 2, 1.6, 0.4, 1.1, 2);
  AddPlant(b, 5.5, 4.5);
  AddPlant(b, -1.2, -4.6);

  b.AddDaylight("scene_light_window", {0.0, 4.7, 2.5}, {0.2, -0.6, -0.77}, 0.28, 0.33, 0.05);
  for (double x : {-3.5, 0.0, 3.5}) {
    for (double y : {-2.5, 2.5}) b.AddCeilingLight(x, y, kHeight, 0.32, true);
  }

  b.AddFillLight(0.12, 0.2);

  b.AddRegion("spawn_door", -5.8, -0.5, -5.0, 0.5);
  b.AddRegion("goal_door", -5.9, -0.4, -5.3, 0.4);
  b.AddRegion("aisle", -0.7, -1.0, 0.7, 3.8);
  b.AddRegion("south_aisle", -4.5, -1.2, 1.5, -0.4);
  b.AddRegion("spawn_east", 4.8, -1.0, 5.6, 0.4);
  b.AddRegion("goal_east", 4.8, -1.0, 5.6, 0.4);
  b.AddRegion("meeting", 1.6, -4.7, 4.0, -4.35);
  b.AddRegion("north_aisle", -4.0, 4.2, 4.0, 4.7);
  return b.Finish();
}

}  // namespace ldt::scenes
