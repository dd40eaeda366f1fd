// The lobby: a 14 m x 12 m hall (x in [-7, 7], y in [-6, 6], 3.5 m high) entered through open
// doors in the south wall from a bright vestibule (daylight), with a reception desk, pillars,
// benches and plants; a 12 m corridor (2.8 m wide) leaves through the east wall.
#include <cmath>

#include "common/math_constants.h"
#include "scenes/furniture.h"
#include "scenes/scene_library.h"

namespace ldt::scenes {
namespace {

constexpr double kT = 0.2;            // wall thickness, m
constexpr double kLobbyHeight = 3.5;  // m
constexpr double kCorridorHeight = 3.0;

// lobby walls with the entrance (south) and the corridor (east) gaps, the vestibule, the corridor
void AddLobbyWalls(SceneBuilder& b) {
  const std::string wall = material::kWallGrey;
  // lobby walls: entrance gap x in [-1.5, 1.5] (south), corridor gap y in [-1.4, 1.4] (east)
  b.AddWall(-7.2, 6.1, 7.2, 6.1, kT, kLobbyHeight, material::kWallWarm);
  b.AddWall(-7.1, -6.2, -7.1, 6.2, kT, kLobbyHeight, material::kWallWarm);
  b.AddWall(-7.2, -6.1, -1.5, -6.1, kT, kLobbyHeight, wall);
  b.AddWall(1.5, -6.1, 7.2, -6.1, kT, kLobbyHeight, wall);
  b.AddWall(7.1, -6.2, 7.1, -1.5, kT, kLobbyHeight, material::kWallWarm);
  b.AddWall(7.1, 1.5, 7.1, 6.2, kT, kLobbyHeight, material::kWallWarm);
  // the vestibule outside the entrance: side walls and a bright glass front (daylight)
  b.AddWall(-1.6, -6.1, -1.6, -8.1, kT, kLobbyHeight, wall);
  b.AddWall(1.6, -6.1, 1.6, -8.1, kT, kLobbyHeight, wall);
  b.AddBox(b.NextName("window"), 0.0, -8.1, 1.5, 1.5, 0.05, 1.5, 0.0, material::kWindow);
  b.AddObstacle(Footprint{0.0, -8.1, 1.5, 0.05, 0.0, 3.0, "wall"});
  // open entrance door leaves swung out against the vestibule walls
  AddDoorLeaf(b, -1.48, -6.75, kPi / 2, 1.2);
  AddDoorLeaf(b, 1.48, -6.75, kPi / 2, 1.2);
  // the corridor to the east
  b.AddWall(7.0, 1.5, 19.2, 1.5, kT, kCorridorHeight, wall);
  b.AddWall(7.0, -1.5, 19.2, -1.5, kT, kCorridorHeight, wall);
  b.AddWall(19.1, -1.6, 19.1, 1.6, kT, kCorridorHeight, wall);
  for (double x : {10.5, 15.0}) AddDoorLeaf(b, x, 1.384, 0.0, 1.0);
  AddDoorLeaf(b, 12.5, -1.384, kPi, 1.0);
}

// reception desk, pillars, a waiting area, plants and a shelf
void AddLobbyFurniture(SceneBuilder& b) {
  // reception desk (an L of two counters) with the receptionist's chair and a monitor
  AddDesk(b, -4.2, 3.0, 0.0, 2.6, 0.6);
  b.AddBox(b.NextName("reception"), -4.2, 2.68, 0.55, 1.3, 0.04, 0.55, 0.0, material::kWoodDark);
  b.AddObstacle(Footprint{-4.2, 2.68, 1.3, 0.04, 0.0, 1.1, "reception"});
  b.AddBox(b.NextName("reception"), -5.48, 2.0, 0.55, 0.04, 0.7, 0.55, 0.0, material::kWoodDark);
  b.AddObstacle(Footprint{-5.48, 2.0, 0.04, 0.7, 0.0, 1.1, "reception"});
  AddChair(b, -4.2, 3.75, -kPi / 2, material::kFabricBlue);
  AddMonitor(b, -3.8, 3.1, 0.74, kPi / 2);
  // pillars, benches (a waiting area), plants by the entrance
  AddPillar(b, -3.0, -1.5, 0.3, kLobbyHeight);
  AddPillar(b, 3.0, -1.5, 0.3, kLobbyHeight);
  AddBench(b, 4.5, -4.6, 0.0, 1.8, 3);
  AddBench(b, 4.5, -2.9, kPi, 1.8, 3);
  AddPlant(b, -2.3, -5.4);
  AddPlant(b, 2.3, -5.4);
  AddPlant(b, 6.4, 5.4);
  AddShelf(b, -6.8, -3.0, kPi / 2, 1.6, 0.4, 1.2, 2);
}

// four ceiling lights over the lobby, two in the corridor, daylight through the entrance, fill
void AddLobbyLights(SceneBuilder& b) {
  // lights: four over the lobby, two in the corridor, daylight through the entrance
  for (double x : {-3.5, 3.5}) {
    for (double y : {-3.0, 3.0}) b.AddCeilingLight(x, y, kLobbyHeight, 0.38, true);
  }
  for (double x : {10.5, 15.5}) b.AddCeilingLight(x, 0.0, kCorridorHeight, 0.38, true);
  b.AddDaylight("scene_light_daylight", {0.0, -7.6, 3.0}, {0.0, 0.7, -0.7}, 0.25, 0.3, 0.05);

  b.AddFillLight(0.12, 0.2);
}

// the named regions that scenarios spawn people in and send them to
void AddLobbyRegions(SceneBuilder& b) {
  b.AddRegion("outside", -1.2, -7.7, 1.2, -6.6);
  b.AddRegion("entrance", -1.2, -5.8, 1.2, -4.8);
  b.AddRegion("lobby", -2.0, -3.0, 2.0, 3.0);
  b.AddRegion("reception", -5.0, 1.9, -3.4, 2.4);
  b.AddRegion("waiting", 3.8, -4.1, 5.2, -3.4);
  b.AddRegion("corridor_mouth", 6.2, -1.1, 8.0, 1.1);
  b.AddRegion("corridor", 9.0, -1.0, 16.0, 1.0);
  b.AddRegion("corridor_end", 17.0, -1.1, 18.7, 1.1);
  b.AddRegion("spawn_north", -2.0, 4.6, 2.0, 5.6);
}

}  // namespace

SceneDescription BuildLobbyScene(const SceneOptions& options) {
  SceneBuilder b("lobby", options);
  b.AddStandardMaterials();
  AddLobbyWalls(b);
  b.AddFloor(-7.0, -8.0, 19.0, 6.0, material::kFloorTile);
  b.AddCeiling(-7.0, -8.0, 7.0, 6.0, kLobbyHeight, material::kCeiling);
  if (options.ceiling) {
    b.AddBox(b.NextName("ceiling"), 13.0, 0.0, kCorridorHeight + 0.02, 6.2, 1.7, 0.02, 0.0,
             material::kCeiling);
  }
  AddLobbyFurniture(b);
  AddLobbyLights(b);
  AddLobbyRegions(b);
  return b.Finish();
}

}  // namespace ldt::scenes
