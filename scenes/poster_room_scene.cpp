// The poster room: a 16 m x 12 m hall (x in [-8, 8], y in [-6, 6]) entered from a foyer through
// the west wall, with six double-sided poster boards in two rows and posters along the long
// walls. Poster designs (background gradient or checker, title band, figure blocks, colours)
// come from the scene seed. Each board face has a presenter spot and an audience area.
#include <cmath>
#include <string>

#include "common/math_constants.h"
#include "scenes/furniture.h"
#include "scenes/scene_library.h"

namespace ldt::scenes {
namespace {

constexpr double kT = 0.2;
constexpr double kHeight = 3.2;

Rgba RandomColour(SceneBuilder& b, double lo, double hi) {
  return Rgba{b.Uniform(lo, hi), b.Uniform(lo, hi), b.Uniform(lo, hi), 1.0};
}

// one poster: a seeded texture on a thin box, a title band and a figure block (3 geoms);
// (x, y) is the poster centre on the board face, `yaw` the direction the poster faces
void AddPoster(SceneBuilder& b, double x, double y, double z, double yaw, double width,
               double height) {
  const std::string name = b.NextName("poster");
  const std::string texture = name + "_tex", mat = name + "_mat";
  const bool checker = b.Uniform(0, 1) < 0.4;
  b.AddAssetXml(TextureXml(texture, "cube", checker ? "checker" : "gradient",
                           RandomColour(b, 0.55, 1.0), RandomColour(b, 0.2, 0.9), 64));
  MaterialOptions poster;
  poster.texture = texture;
  poster.texuniform = false;
  poster.texrepeat_x = checker ? 4 : 1;
  poster.texrepeat_y = checker ? 4 : 1;
  poster.specular = 0.1;
  b.AddAssetXml(MaterialXml(mat, poster));
  const std::string band = name + "_band_mat", figure = name + "_figure_mat";
  MaterialOptions plain;
  plain.rgba = RandomColour(b, 0.05, 0.6);
  b.AddAssetXml(MaterialXml(band, plain));
  plain.rgba = RandomColour(b, 0.1, 0.95);
  b.AddAssetXml(MaterialXml(figure, plain));

  // along the face: local x of the poster is the board's width direction (yaw + pi/2)
  const double ux = std::cos(yaw + kPi / 2), uy = std::sin(yaw + kPi / 2);
  const double nx = std::cos(yaw), ny = std::sin(yaw);
  const double rot = yaw + kPi / 2;
  b.AddBox(name + "_sheet", x, y, z, width / 2, 0.004, height / 2, rot, mat);
  b.AddBox(name + "_band", x + 0.006 * nx, y + 0.006 * ny, z + height * 0.4, width * 0.46, 0.004,
           height * 0.07, rot, band);
  const double fx = b.Uniform(-0.2, 0.2) * width, fz = b.Uniform(-0.25, 0.05) * height;
  b.AddBox(name + "_figure", x + fx * ux + 0.006 * nx, y + fx * uy + 0.006 * ny, z + fz,
           width * b.Uniform(0.15, 0.28), 0.004, height * b.Uniform(0.1, 0.2), rot, figure);
}

// a double-sided board along x at (x, y) with a poster on each face; presenter and audience
// regions in front of each face (indices 2k for the +y face, 2k+1 for the -y face)
void AddPosterBoard(SceneBuilder& b, int index, double x, double y) {
  const std::string name = b.NextName("board");
  const double width = 2.0;
  b.AddBox(name + "_panel", x, y, 1.6, width / 2, 0.025, 0.65, 0.0, material::kWallGrey);
  for (int k = 0; k < 2; ++k) {
    const double lx = (k == 0 ? -1 : 1) * (width / 2 - 0.05);
    b.AddBox(name + "_leg" + std::to_string(k), x + lx, y, 0.475, 0.03, 0.3, 0.475, 0.0,
             material::kMetal);
  }
  b.AddObstacle(Footprint{x, y, width / 2, 0.3, 0.0, 2.25, "board"});
  const double jitter = b.Uniform(-0.1, 0.1);
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    AddPoster(b, x + jitter, y + s * 0.03, 1.6, s * kPi / 2, 1.2, 1.1);
    const int spot = 2 * index + side;
    // the presenter stands beside the poster, the audience in front of it
    b.AddRegion("presenter_" + std::to_string(spot), x + 0.75, y + s * 0.75 - 0.2, x + 1.15,
                y + s * 0.75 + 0.2);
    const double near = y + s * 1.1, far = y + s * 2.0;
    b.AddRegion("audience_" + std::to_string(spot), x - 0.8, std::min(near, far), x + 0.6,
                std::max(near, far));
  }
}

}  // namespace

SceneDescription BuildPosterRoomScene(const SceneOptions& options) {
  SceneBuilder b("poster_room", options);
  b.AddStandardMaterials();
  // hall walls: entrance gap y in [-1.2, 1.2] in the west wall
  b.AddRoomWithWestDoor(8.1, 6.1, 8.2, 6.2, 1.2, kT, kHeight, material::kWallWarm);
  // the foyer west of the entrance
  b.AddWall(-8.0, 1.5, -12.2, 1.5, kT, kHeight, material::kWallGrey);
  b.AddWall(-8.0, -1.5, -12.2, -1.5, kT, kHeight, material::kWallGrey);
  b.AddWall(-12.1, -1.6, -12.1, 1.6, kT, kHeight, material::kWallGrey);
  AddDoorLeaf(b, -12.084, 0.0, kPi / 2, 1.6);
  b.AddFloor(-12.0, -6.0, 8.0, 6.0, material::kCarpet);
  b.AddCeiling(-8.0, -6.0, 8.0, 6.0, kHeight, material::kCeiling);
  if (options.ceiling) {
    b.AddBox(b.NextName("ceiling"), -10.1, 0.0, kHeight + 0.02, 2.2, 1.7, 0.02, 0.0,
             material::kCeiling);
  }

  // two rows of three boards, x jittered from the seed
  int index = 0;
  for (double y : {2.6, -2.6}) {
    for (double x : {-4.0, 0.5, 5.0}) AddPosterBoard(b, index++, x + b.Uniform(-0.3, 0.3), y);
  }
  // posters on the long walls
  for (double x : {-5.5, -1.5, 2.5, 6.0}) {
    AddPoster(b, x, 5.995, 1.6, -kPi / 2, 1.0, 1.0);
    AddPoster(b, x, -5.995, 1.6, kPi / 2, 1.0, 1.0);
  }
  AddPlant(b, 7.5, 5.5);
  AddPlant(b, 7.5, -5.5);

  for (double x : {-5.0, 0.0, 5.0}) {
    for (double y : {-2.6, 2.6}) b.AddCeilingLight(x, y, kHeight, 0.36, true);
  }
  b.AddCeilingLight(-10.0, 0.0, kHeight, 0.36, true);

  b.AddFillLight(0.12, 0.2);

  b.AddRegion("foyer", -11.6, -1.0, -9.5, 1.0);
  b.AddRegion("entrance", -7.8, -0.9, -6.8, 0.9);
  b.AddRegion("aisle", -6.0, -0.9, 6.5, 0.9);
  b.AddRegion("room_east", 6.6, -4.5, 7.6, 4.5);
  b.AddRegion("north_wall", -6.0, 4.8, 6.5, 5.6);
  b.AddRegion("south_wall", -6.0, -5.6, 6.5, -4.8);
  return b.Finish();
}

}  // namespace ldt::scenes
