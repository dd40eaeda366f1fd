#include "scenes/mjcf_shapes.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.h"

namespace ldt::scenes {

std::string MjcfNumber(double value) {
  if (std::abs(value) < 5e-6) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.5f", value);
  std::string text(buffer);
  // drop trailing zeros and a dangling point
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

std::string MjcfRgb(const Rgba& c) {
  return MjcfNumber(c.r) + " " + MjcfNumber(c.g) + " " + MjcfNumber(c.b);
}

std::string MjcfRgba(const Rgba& c) {
  return MjcfRgb(c) + " " + MjcfNumber(c.a);
}

std::string MjcfYawQuat(double yaw) {
  return MjcfNumber(std::cos(yaw / 2)) + " 0 0 " + MjcfNumber(std::sin(yaw / 2));
}

std::string TextureXml(const std::string& name, const std::string& type, const std::string& builtin,
                       const Rgba& rgb1, const Rgba& rgb2, int size_px, double random_marks,
                       const Rgba& mark) {
  std::ostringstream os;
  os << "<texture name=\"" << name << "\" type=\"" << type << "\" builtin=\"" << builtin
     << "\" rgb1=\"" << MjcfRgb(rgb1) << "\" rgb2=\"" << MjcfRgb(rgb2) << "\" width=\"" << size_px
     << "\" height=\"" << size_px << "\"";
  if (random_marks > 0) {
    os << " mark=\"random\" random=\"" << MjcfNumber(random_marks) << "\" markrgb=\""
       << MjcfRgb(mark) << "\"";
  }
  os << "/>\n";
  return os.str();
}

std::string MaterialXml(const std::string& name, const MaterialOptions& o) {
  std::ostringstream os;
  os << "<material name=\"" << name << "\"";
  if (!o.texture.empty()) {
    os << " texture=\"" << o.texture << "\" texrepeat=\"" << MjcfNumber(o.texrepeat_x) << " "
       << MjcfNumber(o.texrepeat_y) << "\" texuniform=\"" << (o.texuniform ? "true" : "false")
       << "\"";
  }
  os << " rgba=\"" << MjcfRgba(o.rgba) << "\" specular=\"" << MjcfNumber(o.specular)
     << "\" shininess=\"" << MjcfNumber(o.shininess) << "\" reflectance=\""
     << MjcfNumber(o.reflectance) << "\" emission=\"" << MjcfNumber(o.emission) << "\"/>\n";
  return os.str();
}

std::string BoxGeomXml(const std::string& name, double cx, double cy, double cz, double hx,
                       double hy, double hz, double yaw, const std::string& material) {
  std::ostringstream os;
  os << "<geom name=\"" << name << "\" type=\"box\" pos=\"" << MjcfNumber(cx) << " "
     << MjcfNumber(cy) << " " << MjcfNumber(cz) << "\" size=\"" << MjcfNumber(hx) << " "
     << MjcfNumber(hy) << " " << MjcfNumber(hz) << "\"";
  if (yaw != 0.0) os << " quat=\"" << MjcfYawQuat(yaw) << "\"";
  os << " material=\"" << material << "\" contype=\"0\" conaffinity=\"0\"/>\n";
  return os.str();
}

std::string CylinderGeomXml(const std::string& name, double x, double y, double z, double radius,
                            double half_height, const std::string& material) {
  std::ostringstream os;
  os << "<geom name=\"" << name << "\" type=\"cylinder\" pos=\"" << MjcfNumber(x) << " "
     << MjcfNumber(y) << " " << MjcfNumber(z) << "\" size=\"" << MjcfNumber(radius) << " "
     << MjcfNumber(half_height) << "\" material=\"" << material
     << "\" contype=\"0\" conaffinity=\"0\"/>\n";
  return os.str();
}

std::string PlaneGeomXml(const std::string& name, double cx, double cy, double z, double hx,
                         double hy, const std::string& material, bool facing_down) {
  std::ostringstream os;
  os << "<geom name=\"" << name << "\" type=\"plane\" pos=\"" << MjcfNumber(cx) << " "
     << MjcfNumber(cy) << " " << MjcfNumber(z) << "\" size=\"" << MjcfNumber(hx) << " "
     << MjcfNumber(hy) << " 0.1\"";
  if (facing_down) os << " quat=\"0 1 0 0\"";
  os << " material=\"" << material << "\" contype=\"0\" conaffinity=\"0\"/>\n";
  return os.str();
}

std::string OccluderKindFromGeomName(const std::string& geom_name) {
  const std::string prefix = "scene_";
  if (geom_name.compare(0, prefix.size(), prefix) != 0) return "";
  const size_t end = geom_name.find('_', prefix.size());
  return geom_name.substr(prefix.size(),
                          end == std::string::npos ? std::string::npos : end - prefix.size());
}

SceneBuilder::SceneBuilder(const std::string& scene_name, const SceneOptions& options)
    : options_(options), rng_(options.seed ^ 0x5CE9E5EEDULL) {
  scene_.name = scene_name;
}

double SceneBuilder::Uniform(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng_);
}

void SceneBuilder::AddAssetXml(const std::string& xml) {
  assets_ += xml;
}

void SceneBuilder::AddWorldbodyXml(const std::string& xml) {
  worldbody_ += xml;
}

void SceneBuilder::AddStandardMaterials() {
  // textures: floor tiles (checker), carpet (speckled flat), ceiling tiles, wood grain (gradient)
  AddAssetXml(TextureXml("scene_tex_floor_tile", "2d", "checker", {0.78, 0.77, 0.74, 1},
                         {0.62, 0.61, 0.58, 1}, 256));
  AddAssetXml(TextureXml("scene_tex_carpet", "2d", "flat", {0.27, 0.30, 0.38, 1},
                         {0.27, 0.30, 0.38, 1}, 256, 0.25, {0.18, 0.20, 0.26, 1}));
  AddAssetXml(TextureXml("scene_tex_ceiling", "2d", "checker", {0.93, 0.93, 0.92, 1},
                         {0.86, 0.86, 0.85, 1}, 128));
  AddAssetXml(TextureXml("scene_tex_wood", "cube", "flat", {0.56, 0.39, 0.22, 1},
                         {0.56, 0.39, 0.22, 1}, 128, 0.12, {0.45, 0.30, 0.16, 1}));
  AddAssetXml(TextureXml("scene_tex_wall", "cube", "flat", {0.74, 0.74, 0.72, 1},
                         {0.74, 0.74, 0.72, 1}, 128, 0.04, {0.66, 0.66, 0.64, 1}));

  auto textured = [](const char* texture, double repeat) {
    MaterialOptions o;
    o.texture = texture;
    o.texrepeat_x = o.texrepeat_y = repeat;
    return o;
  };
  auto plain = [](Rgba rgba, double specular) {
    MaterialOptions o;
    o.rgba = rgba;
    o.specular = specular;
    return o;
  };
  AddAssetXml(MaterialXml(material::kFloorTile, textured("scene_tex_floor_tile", 1.0)));
  AddAssetXml(MaterialXml(material::kCarpet, textured("scene_tex_carpet", 0.5)));
  AddAssetXml(MaterialXml(material::kCeiling, textured("scene_tex_ceiling", 0.8)));
  MaterialOptions wood = textured("scene_tex_wood", 1.0);
  wood.specular = 0.3;
  AddAssetXml(MaterialXml(material::kWood, wood));
  AddAssetXml(MaterialXml(material::kWallGrey, textured("scene_tex_wall", 1.0)));
  AddAssetXml(MaterialXml(material::kWallWarm, plain({0.82, 0.76, 0.64, 1}, 0.1)));
  AddAssetXml(MaterialXml(material::kWallDark, plain({0.36, 0.37, 0.40, 1}, 0.1)));
  AddAssetXml(MaterialXml(material::kWoodDark, plain({0.33, 0.22, 0.13, 1}, 0.3)));
  AddAssetXml(MaterialXml(material::kMetal, plain({0.55, 0.57, 0.60, 1}, 0.7)));
  AddAssetXml(MaterialXml(material::kFabricBlue, plain({0.17, 0.25, 0.48, 1}, 0.05)));
  AddAssetXml(MaterialXml(material::kFabricRed, plain({0.55, 0.16, 0.14, 1}, 0.05)));
  AddAssetXml(MaterialXml(material::kWhiteboard, plain({0.95, 0.95, 0.95, 1}, 0.6)));
  AddAssetXml(MaterialXml(material::kScreen, plain({0.06, 0.07, 0.09, 1}, 0.8)));
  MaterialOptions panel = plain({1.0, 0.98, 0.92, 1}, 0.0);
  panel.emission = 1.0;
  AddAssetXml(MaterialXml(material::kLightPanel, panel));
  AddAssetXml(MaterialXml(material::kLightPanelOff, plain({0.55, 0.55, 0.55, 1}, 0.2)));
  AddAssetXml(MaterialXml(material::kDoor, plain({0.47, 0.33, 0.20, 1}, 0.2)));
  AddAssetXml(MaterialXml(material::kPartition, plain({0.50, 0.55, 0.52, 1}, 0.05)));
  AddAssetXml(MaterialXml(material::kPlant, plain({0.18, 0.42, 0.17, 1}, 0.05)));
  MaterialOptions window = plain({0.75, 0.85, 0.95, 1}, 0.9);
  window.emission = 0.6;
  AddAssetXml(MaterialXml(material::kWindow, window));
}

std::string SceneBuilder::NextName(const std::string& kind) {
  LDT_CHECK(kind.find('_') == std::string::npos, "scene object kinds have no underscore: " << kind);
  const int index = name_counts_[kind]++;
  return "scene_" + kind + "_" + std::to_string(index);
}

void SceneBuilder::AddBox(const std::string& name, double cx, double cy, double cz, double hx,
                          double hy, double hz, double yaw, const std::string& material) {
  worldbody_ += BoxGeomXml(name, cx, cy, cz, hx, hy, hz, yaw, material);
  ++geom_count_;
}

void SceneBuilder::AddCylinder(const std::string& name, double x, double y, double z, double radius,
                               double half_height, const std::string& material) {
  worldbody_ += CylinderGeomXml(name, x, y, z, radius, half_height, material);
  ++geom_count_;
}

int SceneBuilder::AddObstacle(const Footprint& footprint) {
  scene_.obstacles.push_back(footprint);
  return static_cast<int>(scene_.obstacles.size()) - 1;
}

int SceneBuilder::AddSeat(const Seat& seat) {
  scene_.seats.push_back(seat);
  return static_cast<int>(scene_.seats.size()) - 1;
}

void SceneBuilder::AddRegion(const std::string& name, double min_x, double min_y, double max_x,
                             double max_y) {
  LDT_CHECK(min_x < max_x && min_y < max_y, "region " << name << " is empty");
  scene_.regions.push_back(Region{name, min_x, min_y, max_x, max_y});
}

void SceneBuilder::AddLight(const SceneLight& light) {
  scene_.lights.push_back(light);
}

void SceneBuilder::AddWall(double x0, double y0, double x1, double y1, double thickness,
                           double height, const std::string& material) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double length = std::hypot(dx, dy);
  LDT_CHECK(length > 1e-6, "zero-length wall");
  const double yaw = std::atan2(dy, dx);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  AddBox(NextName("wall"), cx, cy, height / 2, length / 2, thickness / 2, height / 2, yaw,
         material);
  Footprint f;
  f.center_x = cx;
  f.center_y = cy;
  f.half_length = length / 2;
  f.half_width = thickness / 2;
  f.yaw = yaw;
  f.height = height;
  f.kind = "wall";
  AddObstacle(f);
}

void SceneBuilder::AddFloor(double min_x, double min_y, double max_x, double max_y,
                            const std::string& material) {
  const double margin = 0.5;
  worldbody_ +=
      PlaneGeomXml(NextName("floor"), 0.5 * (min_x + max_x), 0.5 * (min_y + max_y), 0.0,
                   0.5 * (max_x - min_x) + margin, 0.5 * (max_y - min_y) + margin, material, false);
  ++geom_count_;
  scene_.bounds = Region{"bounds", min_x, min_y, max_x, max_y};
  has_bounds_ = true;
}

void SceneBuilder::AddCeiling(double min_x, double min_y, double max_x, double max_y, double height,
                              const std::string& material) {
  if (!options_.ceiling) return;
  const double margin = 0.3;
  AddBox(NextName("ceiling"), 0.5 * (min_x + max_x), 0.5 * (min_y + max_y), height + 0.02,
         0.5 * (max_x - min_x) + margin, 0.5 * (max_y - min_y) + margin, 0.02, 0.0, material);
}

void SceneBuilder::AddCeilingLight(double x, double y, double ceiling_height, double diffuse,
                                   bool with_light, bool lit_panel) {
  if (options_.ceiling) {
    AddBox(NextName("lamp"), x, y, ceiling_height - 0.01, 0.6, 0.3, 0.01, 0.0,
           lit_panel ? material::kLightPanel : material::kLightPanelOff);
  }
  if (!with_light) return;
  SceneLight light;
  light.name = "scene_light_" + std::to_string(scene_.lights.size());
  light.pos[0] = x;
  light.pos[1] = y;
  light.pos[2] = ceiling_height - 0.1;
  light.dir[0] = 0;
  light.dir[1] = 0;
  light.dir[2] = -1;
  for (int k = 0; k < 3; ++k) {
    light.diffuse[k] = diffuse;
    light.ambient[k] = 0.1 * diffuse;
  }
  light.role = "ceiling";
  AddLight(light);
}

void SceneBuilder::AddRoomWithWestDoor(double wall_x, double wall_y, double end_x, double end_y,
                                       double door_half_width, double thickness, double height,
                                       const std::string& material) {
  AddWall(-end_x, wall_y, end_x, wall_y, thickness, height, material);
  AddWall(-end_x, -wall_y, end_x, -wall_y, thickness, height, material);
  AddWall(wall_x, -end_y, wall_x, end_y, thickness, height, material);
  AddWall(-wall_x, -end_y, -wall_x, -door_half_width, thickness, height, material);
  AddWall(-wall_x, door_half_width, -wall_x, end_y, thickness, height, material);
}

void SceneBuilder::AddDaylight(const std::string& name, const std::array<double, 3>& pos,
                               const std::array<double, 3>& dir, double diffuse,
                               double blue_diffuse, double ambient) {
  SceneLight light;
  light.name = name;
  for (int k = 0; k < 3; ++k) {
    light.pos[k] = pos[k];
    light.dir[k] = dir[k];
    light.diffuse[k] = diffuse;
    light.ambient[k] = ambient;
  }
  light.diffuse[2] = blue_diffuse;
  light.directional = true;
  light.role = "window";
  AddLight(light);
}

void SceneBuilder::AddFillLight(double diffuse, double ambient) {
  SceneLight light;
  light.name = "scene_light_fill";
  light.pos[0] = 0.5 * (scene_.bounds.min_x + scene_.bounds.max_x);
  light.pos[1] = 0.5 * (scene_.bounds.min_y + scene_.bounds.max_y);
  light.pos[2] = 2.5;
  // mostly down, a little sideways so walls facing either way get some light
  light.dir[0] = 0.3;
  light.dir[1] = 0.2;
  light.dir[2] = -0.93;
  for (int k = 0; k < 3; ++k) {
    light.diffuse[k] = diffuse;
    light.ambient[k] = ambient;
  }
  light.directional = true;
  light.role = "ceiling";
  AddLight(light);
}

SceneDescription SceneBuilder::Finish() {
  LDT_CHECK(has_bounds_, "scene " << scene_.name << " has no floor");
  scene_.assets_mjcf = assets_;
  scene_.worldbody_mjcf = worldbody_;
  return scene_;
}

}  // namespace ldt::scenes
