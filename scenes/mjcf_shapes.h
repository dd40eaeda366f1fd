#pragma once
// Shared MJCF helpers for the scene library: number formatting, textures and materials, static
// box / cylinder / plane geoms, and a SceneBuilder that accumulates one SceneDescription (MJCF text
// plus the 2-D floor plan) while scene code places walls, lights and furniture.
//
// Naming: every MJCF name a scene writes starts with "scene_". Geoms are named
// "scene_<kind>_<index>[_<part>]" where <kind> has no underscore ("wall", "table", "chair", ...),
// so OccluderKindFromGeomName() can read the object type back from a geom name.
// World frame: REP-103, z up, floor at z = 0, metres, radians.
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "scenes/scene.h"

namespace ldt::scenes {

/// An RGBA colour, components in [0, 1].
struct Rgba {
  double r = 0.5, g = 0.5, b = 0.5, a = 1.0;
};

/// Formats a number for MJCF text: fixed point, at most 5 decimals, trailing zeros dropped.
std::string MjcfNumber(double value);

/// "r g b" of a colour (alpha dropped), for texture rgb1/rgb2 attributes.
std::string MjcfRgb(const Rgba& colour);

/// "r g b a" of a colour, for rgba attributes.
std::string MjcfRgba(const Rgba& colour);

/// The MJCF quaternion "w x y z" of a rotation by `yaw` radians about +z.
std::string MjcfYawQuat(double yaw);

/// A <texture> element: `builtin` is "checker", "flat" or "gradient"; `type` is "2d" or "cube";
/// `random_marks` > 0 adds MuJoCo's random speckle marks of colour `mark` (fraction of pixels).
std::string TextureXml(const std::string& name, const std::string& type, const std::string& builtin,
                       const Rgba& rgb1, const Rgba& rgb2, int size_px, double random_marks = 0.0,
                       const Rgba& mark = Rgba{0, 0, 0, 1});

/// Options of a <material> element.
struct MaterialOptions {
  std::string texture;    // texture name, empty for none
  Rgba rgba{1, 1, 1, 1};  // multiplies the texture colour
  double texrepeat_x = 1, texrepeat_y = 1;
  bool texuniform = true;  // texrepeat counts repeats per metre
  double specular = 0.2, shininess = 0.2, reflectance = 0.0, emission = 0.0;
};

/// A <material> element.
std::string MaterialXml(const std::string& name, const MaterialOptions& options);

/// A static box geom centred at (cx, cy, cz) with half sizes (hx, hy, hz), turned by `yaw` about z.
std::string BoxGeomXml(const std::string& name, double cx, double cy, double cz, double hx,
                       double hy, double hz, double yaw, const std::string& material);

/// A static vertical cylinder geom centred at (x, y, z), radius and half height in metres.
std::string CylinderGeomXml(const std::string& name, double x, double y, double z, double radius,
                            double half_height, const std::string& material);

/// A static plane geom at height z with half extents (hx, hy); `facing_down` flips its normal.
std::string PlaneGeomXml(const std::string& name, double cx, double cy, double z, double hx,
                         double hy, const std::string& material, bool facing_down);

/// The object kind encoded in a scene geom name ("scene_table_3_leg0" -> "table"); empty when the
/// name does not start with "scene_".
std::string OccluderKindFromGeomName(const std::string& geom_name);

/// Names of the standard materials AddStandardMaterials() defines.
namespace material {
inline constexpr const char* kWallGrey = "scene_mat_wall_grey";
inline constexpr const char* kWallWarm = "scene_mat_wall_warm";
inline constexpr const char* kWallDark = "scene_mat_wall_dark";
inline constexpr const char* kFloorTile = "scene_mat_floor_tile";
inline constexpr const char* kCarpet = "scene_mat_carpet";
inline constexpr const char* kCeiling = "scene_mat_ceiling";
inline constexpr const char* kWood = "scene_mat_wood";
inline constexpr const char* kWoodDark = "scene_mat_wood_dark";
inline constexpr const char* kMetal = "scene_mat_metal";
inline constexpr const char* kFabricBlue = "scene_mat_fabric_blue";
inline constexpr const char* kFabricRed = "scene_mat_fabric_red";
inline constexpr const char* kWhiteboard = "scene_mat_whiteboard";
inline constexpr const char* kScreen = "scene_mat_screen";
inline constexpr const char* kLightPanel = "scene_mat_light_panel";
inline constexpr const char* kLightPanelOff = "scene_mat_light_panel_off";
inline constexpr const char* kDoor = "scene_mat_door";
inline constexpr const char* kPartition = "scene_mat_partition";
inline constexpr const char* kPlant = "scene_mat_plant";
inline constexpr const char* kWindow = "scene_mat_window";
}  // namespace material

/// Accumulates one scene. Scene code calls the Add* functions; Finish() returns the description.
/// Every Add* that places a solid object also records its floor footprint as an obstacle.
class SceneBuilder {
 public:
  SceneBuilder(const std::string& scene_name, const SceneOptions& options);

  /// The scene's seeded generator (procedural placement); seeded from SceneOptions::seed.
  std::mt19937_64& Rng() { return rng_; }
  /// A uniform number in [lo, hi) from Rng().
  double Uniform(double lo, double hi);
  const SceneOptions& Options() const { return options_; }

  /// Appends raw MJCF to <asset> / <worldbody>.
  void AddAssetXml(const std::string& xml);
  void AddWorldbodyXml(const std::string& xml);

  /// Defines the standard textures and materials (names in ldt::scenes::material).
  void AddStandardMaterials();

  /// Returns a fresh object name "scene_<kind>_<n>" (n counts per kind from 0).
  std::string NextName(const std::string& kind);

  /// A box geom (no obstacle recorded).
  void AddBox(const std::string& name, double cx, double cy, double cz, double hx, double hy,
              double hz, double yaw, const std::string& material);
  /// A vertical cylinder geom (no obstacle recorded).
  void AddCylinder(const std::string& name, double x, double y, double z, double radius,
                   double half_height, const std::string& material);
  /// Records a floor footprint for crowd repulsion; returns its index in obstacles.
  int AddObstacle(const Footprint& footprint);
  /// Records a seat; returns its index in seats.
  int AddSeat(const Seat& seat);
  /// Records a named region (min/max corners in metres).
  void AddRegion(const std::string& name, double min_x, double min_y, double max_x, double max_y);
  /// Records a light.
  void AddLight(const SceneLight& light);

  /// A wall from (x0, y0) to (x1, y1) (its centre line), `thickness` and `height` in metres; a box
  /// geom plus a "wall" obstacle.
  void AddWall(double x0, double y0, double x1, double y1, double thickness, double height,
               const std::string& material);
  /// The four walls of a rectangular room centred on the origin with a doorway in its west wall
  /// (x = -wall_x) for |y| < door_half_width: the north and south walls' centre lines lie at
  /// y = +-wall_y and run over |x| <= end_x, the east and west walls' at x = +-wall_x over
  /// |y| <= end_y (metres; end_* = wall_* + thickness / 2 closes the corners).
  void AddRoomWithWestDoor(double wall_x, double wall_y, double end_x, double end_y,
                           double door_half_width, double thickness, double height,
                           const std::string& material);
  /// A directional daylight source of role "window" at `pos` (m) shining along `dir` (unit
  /// vector): diffuse `diffuse` in red and green and `blue_diffuse` in blue, grey `ambient`.
  void AddDaylight(const std::string& name, const std::array<double, 3>& pos,
                   const std::array<double, 3>& dir, double diffuse, double blue_diffuse,
                   double ambient);
  /// The floor plane over the rectangle (slightly larger than it); sets the scene bounds.
  void AddFloor(double min_x, double min_y, double max_x, double max_y,
                const std::string& material);
  /// A thin ceiling slab at `height` over the rectangle (skipped when SceneOptions::ceiling is
  /// off).
  void AddCeiling(double min_x, double min_y, double max_x, double max_y, double height,
                  const std::string& material);
  /// A ceiling light panel (emissive geom, only with a ceiling) and, when `with_light`, a
  /// SceneLight of role "ceiling" just below it with the given diffuse level.
  void AddCeilingLight(double x, double y, double ceiling_height, double diffuse, bool with_light,
                       bool lit_panel = true);

  /// A directional fill light of role "ceiling" (light bounced off ceiling and walls): OpenGL
  /// spot lights attenuate their ambient part too, so without it ceilings and walls turn black.
  void AddFillLight(double diffuse, double ambient);

  /// Number of geoms written so far.
  int GeomCount() const { return geom_count_; }

  /// The finished description. Bounds come from AddFloor (checked to have been called).
  SceneDescription Finish();

 private:
  SceneDescription scene_;
  SceneOptions options_;
  std::mt19937_64 rng_;
  std::map<std::string, int> name_counts_;
  std::string assets_;
  std::string worldbody_;
  int geom_count_ = 0;
  bool has_bounds_ = false;
};

}  // namespace ldt::scenes
