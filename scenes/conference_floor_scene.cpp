// The conference floor: an 18 m x 12 m hall (x in [-9, 9], y in [-6, 6]) with three round tables
// (four chairs each, a seeded rotation of the ring), two long tables with laptops and monitors
// and chairs along one side, a projection screen on the north wall; entrance in the south wall.
#include <cmath>

#include "common/math_constants.h"
#include "scenes/furniture.h"
#include "scenes/scene_library.h"

namespace ldt::scenes {
namespace {

constexpr double kT = 0.2;
constexpr double kHeight = 3.4;

// a round table with `chairs` chairs on a ring facing its centre
void AddRoundTableWithChairs(SceneBuilder& b, double x, double y, int chairs) {
  AddRoundTable(b, x, y, 0.75, 0.74, material::kWood);
  const double offset = b.Uniform(0.0, 2 * kPi);
  for (int k = 0; k < chairs; ++k) {
    const double angle = offset + 2 * kPi * k / chairs + b.Uniform(-0.12, 0.12);
    const double r = 1.12 + b.Uniform(0.0, 0.1);
    AddChair(b, x + r * std::cos(angle), y + r * std::sin(angle), angle + kPi,
             k % 2 == 0 ? material::kFabricBlue : material::kFabricRed);
  }
}

// a long table along x with three working places on its south side (chair, laptop) and two
// monitors at its back edge
void AddWorkTable(SceneBuilder& b, double x, double y) {
  AddTable(b, x, y, 0.0, 2.6, 0.8, 0.74, material::kWood);
  for (double dx : {-0.85, 0.0, 0.85}) {
    AddChair(b, x + dx + b.Uniform(-0.05, 0.05), y - 0.72 - b.Uniform(0.0, 0.12),
             kPi / 2 + b.Uniform(-0.2, 0.2), material::kFabricBlue);
    AddLaptop(b, x + dx, y - 0.15, 0.74, -kPi / 2 + b.Uniform(-0.2, 0.2));
  }
  for (double dx : {-0.6, 0.6}) AddMonitor(b, x + dx, y + 0.28, 0.74, -kPi / 2);
}

}  // namespace

SceneDescription BuildConferenceFloorScene(const SceneOptions& options) {
  SceneBuilder b("conference_floor", options);
  b.AddStandardMaterials();
  b.AddWall(-9.2, 6.1, 9.2, 6.1, kT, kHeight, material::kWallGrey);
  b.AddWall(-9.1, -6.2, -9.1, 6.2, kT, kHeight, material::kWallGrey);
  b.AddWall(9.1, -6.2, 9.1, 6.2, kT, kHeight, material::kWallGrey);
  b.AddWall(-9.2, -6.1, -1.2, -6.1, kT, kHeight, material::kWallGrey);
  b.AddWall(1.2, -6.1, 9.2, -6.1, kT, kHeight, material::kWallGrey);
  b.AddFloor(-9.0, -6.0, 9.0, 6.0, material::kCarpet);
  b.AddCeiling(-9.0, -6.0, 9.0, 6.0, kHeight, material::kCeiling);
  // projection screen on the north wall
  b.AddBox(b.NextName("screen"), 0.0, 5.98, 1.9, 2.0, 0.02, 0.9, 0.0, material::kWhiteboard);

  for (double x : {-5.0, 0.0, 5.0}) AddRoundTableWithChairs(b, x + b.Uniform(-0.3, 0.3), 2.4, 4);
  AddWorkTable(b, -4.5, -2.6);
  AddWorkTable(b, 4.5, -2.6);
  AddPlant(b, -8.5, -5.5);
  AddPlant(b, 8.5, 5.5);

  for (double x : {-6.0, 0.0, 6.0}) {
    for (double y : {-3.0, 3.0}) b.AddCeilingLight(x, y, kHeight, 0.36, true);
  }

  b.AddFillLight(0.12, 0.2);

  b.AddRegion("entrance", -0.8, -5.8, 0.8, -5.0);
  b.AddRegion("spawn_west", -8.6, -1.0, -7.6, 1.0);
  b.AddRegion("goal_west", -8.6, -1.0, -7.6, 1.0);
  b.AddRegion("spawn_east", 7.6, -1.0, 8.6, 1.0);
  b.AddRegion("goal_east", 7.6, -1.0, 8.6, 1.0);
  b.AddRegion("center", -2.0, -0.7, 2.0, 0.7);
  b.AddRegion("standing_west", -8.5, 1.5, -7.2, 5.0);
  b.AddRegion("standing_east", 7.2, 1.5, 8.5, 5.0);
  b.AddRegion("front", -2.0, 4.6, 2.0, 5.5);
  b.AddRegion("south_aisle", -2.0, -5.0, 2.0, -3.6);
  return b.Finish();
}

}  // namespace ldt::scenes
