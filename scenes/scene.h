#pragma once
// A static indoor environment: its MuJoCo geometry (as MJCF text), its lights, and the 2-D floor
// plan the crowd model needs (walls and furniture footprints, seats, walkable area).
// World frame: REP-103, z up, floor at z = 0, metres.
#include <cstdint>
#include <string>
#include <vector>

namespace ldt::scenes {

/// An oriented rectangle on the floor (furniture or wall footprint), metres / radians.
struct Footprint {
  double center_x = 0, center_y = 0;       // m
  double half_length = 0, half_width = 0;  // m, along the rectangle's own x and y
  double yaw = 0;                          // rad
  double height = 0;                       // m (top of the object; walls are tall)
  std::string kind;                        // "wall", "table", "chair", "board", ...
};

/// A place where a person can sit: seat centre on the floor plane and the facing direction.
struct Seat {
  double x = 0, y = 0;      // m
  double yaw = 0;           // rad, direction the seated person faces
  double height = 0.45;     // m, seat surface height
  int obstacle_index = -1;  // index in SceneDescription::obstacles of the chair/bench, -1 if none
};

/// A light source of the scene; the lighting schedule scales `diffuse` over time.
struct SceneLight {
  std::string name;
  double pos[3] = {0, 0, 2.8};  // m
  double dir[3] = {0, 0, -1};   // unit vector
  double diffuse[3] = {0.6, 0.6, 0.6};
  double ambient[3] = {0.1, 0.1, 0.1};
  bool directional = false;
  bool cast_shadow = false;
  std::string role = "ceiling";  // "ceiling", "window" (daylight), "lamp"
  double cutoff_deg = 75.0;      // spot cone half angle, degrees (MJCF light cutoff)
  double exponent = 2.0;         // spot intensity fall-off (MJCF light exponent)
};

/// A named region of the floor (spawn area, goal area, entrance), axis-aligned, metres.
struct Region {
  std::string name;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

/// Everything a world builder needs from a scene. Immutable once built.
struct SceneDescription {
  std::string name;
  std::string assets_mjcf;     // children of <asset>: textures and materials of the scene
  std::string worldbody_mjcf;  // children of <worldbody>: floor, walls, ceiling, furniture
  std::vector<SceneLight> lights;
  std::vector<Footprint> obstacles;  // walls and furniture, for crowd repulsion
  std::vector<Seat> seats;
  std::vector<Region> regions;  // named areas: "spawn_*", "goal_*", "entrance", ...
  Region bounds;                // the walkable floor's bounding box
};

/// Options every scene builder accepts.
struct SceneOptions {
  uint64_t seed = 0;    // procedural placement (furniture jitter, poster textures)
  bool ceiling = true;  // a ceiling plane (off for top-down debugging views)
};

/// Builds a scene by name ("corridor", "furniture_room", ...). Throws ldt::InputError listing the
/// known names when `name` is unknown.
SceneDescription BuildScene(const std::string& name, const SceneOptions& options);

/// Names of all scenes BuildScene knows, sorted.
std::vector<std::string> SceneNames();

/// Looks up a region by name; throws ldt::InputError naming the scene and the region if absent.
const Region& FindRegion(const SceneDescription& scene, const std::string& name);

}  // namespace ldt::scenes
