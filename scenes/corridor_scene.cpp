// The corridor (and its poorly lit twin): a 20 m x 2.8 m hallway along x with 3 m walls, doors on
// both sides, an alcove in each long wall (a bench in the north one), ceiling lights every 3 m.
#include <cmath>

#include "common/math_constants.h"
#include "scenes/furniture.h"
#include "scenes/scene_library.h"

namespace ldt::scenes {
namespace {

constexpr double kHalfLength = 10.0;  // m, inner half length along x
constexpr double kHalfWidth = 1.4;    // m, inner half width along y
constexpr double kWallHeight = 3.0;   // m
constexpr double kThickness = 0.2;    // m
constexpr double kAlcoveDepth = 1.2;  // m

SceneDescription BuildHallway(const std::string& name, const SceneOptions& options, bool dark) {
  SceneBuilder b(name, options);
  b.AddStandardMaterials();
  const std::string wall = dark ? material::kWallDark : material::kWallGrey;
  const double c = kHalfWidth + kThickness / 2;  // wall centre line
  const double e = kHalfLength + kThickness;     // wall ends overlap the end walls
  const double back = c + kAlcoveDepth;          // alcove back wall centre line

  // long walls with one alcove each: north alcove x in [-3, -1], south alcove x in [3, 5]
  b.AddWall(-e, c, -3.0, c, kThickness, kWallHeight, wall);
  b.AddWall(-3.0, c, -3.0, back, kThickness, kWallHeight, wall);
  b.AddWall(-3.0, back, -1.0, back, kThickness, kWallHeight, wall);
  b.AddWall(-1.0, back, -1.0, c, kThickness, kWallHeight, wall);
  b.AddWall(-1.0, c, e, c, kThickness, kWallHeight, wall);
  b.AddWall(-e, -c, 3.0, -c, kThickness, kWallHeight, wall);
  b.AddWall(3.0, -c, 3.0, -back, kThickness, kWallHeight, wall);
  b.AddWall(3.0, -back, 5.0, -back, kThickness, kWallHeight, wall);
  b.AddWall(5.0, -back, 5.0, -c, kThickness, kWallHeight, wall);
  b.AddWall(5.0, -c, e, -c, kThickness, kWallHeight, wall);
  // end walls
  b.AddWall(-kHalfLength - kThickness / 2, -c, -kHalfLength - kThickness / 2, c, kThickness,
            kWallHeight, wall);
  b.AddWall(kHalfLength + kThickness / 2, -c, kHalfLength + kThickness / 2, c, kThickness,
            kWallHeight, wall);

  const double min_y = -kHalfWidth - kAlcoveDepth, max_y = kHalfWidth + kAlcoveDepth;
  b.AddFloor(-kHalfLength, min_y, kHalfLength, max_y,
             dark ? material::kCarpet : material::kFloorTile);
  b.AddCeiling(-kHalfLength, min_y, kHalfLength, max_y, kWallHeight, material::kCeiling);

  // doors on the wall faces (visual: the walls are the obstacles)
  const double face = kHalfWidth - 0.016;
  for (double x : {-7.0, 2.0, 7.5}) AddDoorLeaf(b, x, face, 0.0, 1.0);
  for (double x : {-6.0, -0.5, 8.0}) AddDoorLeaf(b, x, -face, kPi, 1.0);
  AddDoorLeaf(b, -kHalfLength + 0.016, 0.0, kPi / 2, 1.6);
  AddDoorLeaf(b, kHalfLength - 0.016, 0.0, -kPi / 2, 1.6);

  // a bench in the north alcove (people may sit there), a plant in the south alcove
  AddBench(b, -2.0, kHalfWidth + kAlcoveDepth - 0.3, -kPi, 1.6, 2);
  AddPlant(b, 4.6, -kHalfWidth - kAlcoveDepth + 0.4);

  // ceiling lights every 3 m; the dark twin has dim lamps and every other panel failed
  int index = 0;
  for (double x = -9.0; x <= 9.0 + 1e-9; x += 3.0, ++index) {
    const bool lit = !dark || index % 2 == 0;
    b.AddCeilingLight(x, 0.0, kWallHeight, dark ? 0.12 : 0.42, lit, lit);
  }

  b.AddFillLight(dark ? 0.03 : 0.12, dark ? 0.05 : 0.2);

  // regions
  b.AddRegion("spawn_west", -9.6, -1.0, -8.2, 1.0);
  b.AddRegion("spawn_east", 8.2, -1.0, 9.6, 1.0);
  b.AddRegion("goal_west", -9.7, -1.1, -8.8, 1.1);
  b.AddRegion("goal_east", 8.8, -1.1, 9.7, 1.1);
  b.AddRegion("middle", -1.5, -1.0, 1.5, 1.0);
  b.AddRegion("alcove_north", -2.8, kHalfWidth + 0.1, -1.2, kHalfWidth + kAlcoveDepth - 0.6);
  b.AddRegion("alcove_south", 3.2, -kHalfWidth - kAlcoveDepth + 0.9, 4.8, -kHalfWidth - 0.1);
  return b.Finish();
}

}  // namespace

SceneDescription BuildCorridorScene(const SceneOptions& options) {
  return BuildHallway("corridor", options, false);
}

SceneDescription BuildDarkHallwayScene(const SceneOptions& options) {
  return BuildHallway("dark_hallway", options, true);
}

}  // namespace ldt::scenes
