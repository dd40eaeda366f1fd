#pragma once
// Assembles one MJCF document from scene + robot + people, compiles it, and binds the pieces the
// simulation drives every frame (robot mocap body, people rigs, cameras, lights).
#include <memory>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "scenes/scene.h"
#include "sim/humanoid/appearance.h"
#include "sim/humanoid/humanoid_rig.h"
#include "sim/render/render_quality.h"
#include "sim/world/mujoco_handles.h"

namespace ldt::sim {

/// One person to place in the world.
struct PersonSpec {
  int id = 1;  // global id (>= 1)
  Appearance appearance;
};

/// Everything the world document is made of. Immutable input of BuildWorld.
struct WorldSpec {
  scenes::SceneDescription scene;
  robot::RobotModel robot;
  std::vector<PersonSpec> people;
  RenderQuality quality;
};

/// What a model geom belongs to, for segmentation and occluder labels.
enum class GeomOwner { kScene, kRobot, kPerson };

/// A person bound to the compiled model.
struct PersonBinding {
  int id = 0;
  std::string prefix;      // "p<id>_"
  int root_body = -1;      // body id of "<prefix>root"
  std::vector<int> geoms;  // geom ids of the person
  std::unique_ptr<HumanoidRig> rig;
};

/// The compiled world: model, data and bindings. Owns everything.
struct World {
  ModelPtr model;
  DataPtr data;
  int robot_mocap = -1;                  // mocap index of the robot's root body
  std::vector<PersonBinding> people;     // same order as WorldSpec::people
  std::vector<GeomOwner> geom_owner;     // per model geom
  std::vector<int> geom_person;          // per model geom: person id, 0 if not a person
  std::vector<std::string> light_roles;  // per model light: the scene light's role
  int max_width = 0, max_height = 0;     // largest camera image
};

/// The MJCF document of the world (exposed for debugging and tests).
std::string WorldMjcf(const WorldSpec& spec);

/// Builds and compiles the world. Throws ldt::InputError if MuJoCo rejects the document.
World BuildWorld(const WorldSpec& spec);

}  // namespace ldt::sim
