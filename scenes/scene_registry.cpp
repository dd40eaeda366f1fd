// BuildScene / SceneNames / FindRegion: the table of known scenes.
#include <map>

#include "common/error.h"
#include "scenes/scene.h"
#include "scenes/scene_library.h"

namespace ldt::scenes {
namespace {

using Builder = SceneDescription (*)(const SceneOptions&);

const std::map<std::string, Builder>& Registry() {
  static const std::map<std::string, Builder> registry = {
      {"conference_floor", &BuildConferenceFloorScene},
      {"corridor", &BuildCorridorScene},
      {"dark_hallway", &BuildDarkHallwayScene},
      {"furniture_room", &BuildFurnitureRoomScene},
      {"lobby", &BuildLobbyScene},
      {"office", &BuildOfficeScene},
      {"poster_room", &BuildPosterRoomScene},
  };
  return registry;
}

std::string JoinNames() {
  std::string text;
  for (const std::string& name : SceneNames()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

SceneDescription BuildScene(const std::string& name, const SceneOptions& options) {
  const auto it = Registry().find(name);
  if (it == Registry().end()) {
    throw InputError("unknown scene \"" + name + "\"; known scenes: " + JoinNames());
  }
  return it->second(options);
}

std::vector<std::string> SceneNames() {
  std::vector<std::string> names;
  for (const auto& entry : Registry()) names.push_back(entry.first);
  return names;
}

const Region& FindRegion(const SceneDescription& scene, const std::string& name) {
  for (const Region& region : scene.regions) {
    if (region.name == name) return region;
  }
  std::string known;
  for (const Region& region : scene.regions) known += (known.empty() ? "" : ", ") + region.name;
  throw InputError("scene \"" + scene.name + "\" has no region \"" + name +
                   "\"; its regions: " + known);
}

}  // namespace ldt::scenes
