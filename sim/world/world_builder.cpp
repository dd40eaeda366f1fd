#include "sim/world/world_builder.h"

#include <algorithm>
#include <sstream>

#include "common/error.h"
#include "robot/mjcf_writer.h"
#include "sim/humanoid/humanoid_body.h"

namespace ldt::sim {
namespace {

const char* kRobotPrefix = "robot_";

std::string Triple(const double v[3]) {
  std::ostringstream os;
  os << v[0] << " " << v[1] << " " << v[2];
  return os.str();
}

}  // namespace

std::string WorldMjcf(const WorldSpec& spec) {
  int width = 64, height = 64;
  for (const auto& cam : spec.robot.cameras) {
    width = std::max(width, cam.width);
    height = std::max(height, cam.height);
  }
  const RenderQuality& q = spec.quality;
  std::ostringstream os;
  os << "<mujoco model=\"ldtrack_" << spec.scene.name << "\">\n"
     << "<compiler angle=\"radian\"/>\n"
     << "<option gravity=\"0 0 0\"/>\n"
     // extent fixes the clip planes: znear = 0.005*10 = 5 cm, zfar = 6*10 = 60 m
     << "<statistic extent=\"10\" center=\"0 0 1\"/>\n"
     << "<visual>\n"
     << "  <global offwidth=\"" << width << "\" offheight=\"" << height << "\"/>\n"
     << "  <quality shadowsize=\"" << q.shadow_size << "\" offsamples=\"" << q.offscreen_samples
     << "\" numslices=\"" << q.num_slices << "\" numstacks=\"" << q.num_stacks << "\" numquads=\""
     << q.num_quads
     << "\"/>\n"
     // no headlight: only the scene's lights (and their schedule) light the world
     << "  <headlight active=\"0\" ambient=\"0 0 0\" diffuse=\"0 0 0\" specular=\"0 0 0\"/>\n"
     << "  <map znear=\"0.005\" zfar=\"6\"/>\n"
     << "</visual>\n"
     << "<asset>\n"
     << spec.scene.assets_mjcf << "\n";
  for (const auto& person : spec.people)
    os << HumanoidAssetsMjcf(person.appearance, "p" + std::to_string(person.id) + "_") << "\n";
  os << "</asset>\n"
     << "<worldbody>\n";
  for (const auto& light : spec.scene.lights) {
    os << "<light name=\"" << light.name << "\" pos=\"" << Triple(light.pos) << "\" dir=\""
       << Triple(light.dir) << "\" diffuse=\"" << Triple(light.diffuse) << "\" ambient=\""
       << Triple(light.ambient) << "\" specular=\"0.1 0.1 0.1\" directional=\""
       << (light.directional ? "true" : "false") << "\" castshadow=\""
       << (light.cast_shadow || q.shadows ? "true" : "false") << "\" cutoff=\"" << light.cutoff_deg
       << "\" exponent=\"" << light.exponent << "\"/>\n";
  }
  os << spec.scene.worldbody_mjcf << "\n" << robot::RobotBodyMjcf(spec.robot, kRobotPrefix) << "\n";
  for (const auto& person : spec.people) {
    os << HumanoidBodyMjcf(person.appearance, "p" + std::to_string(person.id) + "_") << "\n";
  }
  os << "</worldbody>\n</mujoco>\n";
  return os.str();
}

World BuildWorld(const WorldSpec& spec) {
  for (size_t i = 0; i < spec.people.size(); ++i) {
    LDT_CHECK(spec.people[i].id >= 1, "person ids start at 1");
    for (size_t j = 0; j < i; ++j)
      LDT_CHECK(spec.people[j].id != spec.people[i].id,
                "duplicate person id " << spec.people[i].id);
  }
  World world;
  world.model = LoadModelFromString(WorldMjcf(spec), "world of scene '" + spec.scene.name + "'");
  world.data = MakeData(world.model.get());
  const mjModel* m = world.model.get();

  // robot root: a mocap body
  const std::string root = robot::RobotRootBodyName(kRobotPrefix);
  const int robot_body = mj_name2id(m, mjOBJ_BODY, root.c_str());
  LDT_CHECK(robot_body >= 0, "robot root body " << root << " missing");
  world.robot_mocap = m->body_mocapid[robot_body];
  LDT_CHECK(world.robot_mocap >= 0, "robot root body is not mocap");

  // people: rigs and geom ownership (every geom whose root body is the person's root)
  world.geom_owner.assign(m->ngeom, GeomOwner::kScene);
  world.geom_person.assign(m->ngeom, 0);
  for (const auto& person : spec.people) {
    PersonBinding b;
    b.id = person.id;
    b.prefix = "p" + std::to_string(person.id) + "_";
    b.root_body = mj_name2id(m, mjOBJ_BODY, (b.prefix + "root").c_str());
    LDT_CHECK(b.root_body >= 0, "person body " << b.prefix << "root missing");
    b.rig = std::make_unique<HumanoidRig>(m, b.prefix, person.appearance);
    world.people.push_back(std::move(b));
  }
  for (int g = 0; g < m->ngeom; ++g) {
    const int root_body = m->body_rootid[m->geom_bodyid[g]];
    if (root_body == robot_body) {
      world.geom_owner[g] = GeomOwner::kRobot;
      continue;
    }
    for (auto& b : world.people) {
      if (root_body == b.root_body) {
        world.geom_owner[g] = GeomOwner::kPerson;
        world.geom_person[g] = b.id;
        b.geoms.push_back(g);
      }
    }
  }
  for (const auto& light : spec.scene.lights) world.light_roles.push_back(light.role);
  for (const auto& cam : spec.robot.cameras) {
    world.max_width = std::max(world.max_width, cam.width);
    world.max_height = std::max(world.max_height, cam.height);
  }
  return world;
}

}  // namespace ldt::sim
