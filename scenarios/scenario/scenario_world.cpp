#include "scenarios/scenario/scenario_world.h"

#include <memory>
#include <random>

#include "sim/lighting/lighting_schedule.h"

namespace ldt::scenarios {

std::vector<sim::PersonSpec> PeopleFor(const ScenarioSpec& spec) {
  // appearance stream separate from the crowd's so adding motion features keeps looks stable
  std::mt19937_64 rng(spec.seed * 0x9E3779B97F4A7C15ULL + 0xA11CE);
  std::vector<sim::PersonSpec> people;
  int id = 1;
  for (const auto& group : spec.crowd.groups) {
    const bool similar = group.clothing && *group.clothing == "similar";
    const sim::Appearance base = sim::RandomAppearance(rng);
    for (int k = 0; k < group.count; ++k) {
      sim::PersonSpec p;
      p.id = id++;
      p.appearance = similar ? (k == 0 ? base : sim::SimilarAppearance(base, rng))
                             : sim::RandomAppearance(rng);
      people.push_back(p);
    }
  }
  return people;
}

sim::WorldSpec WorldSpecFor(const ScenarioSpec& spec) {
  sim::WorldSpec w;
  w.scene = scenes::BuildScene(spec.scene, spec.scene_options);
  w.robot = spec.robot;
  w.people = PeopleFor(spec);
  w.quality = spec.quality;
  return w;
}

std::unique_ptr<sim::Simulation> MakeSimulation(const ScenarioSpec& spec) {
  sim::WorldSpec world = WorldSpecFor(spec);
  auto crowd = sim::MakeCrowdModel(spec.crowd, world.scene, spec.seed);
  // the lighting schedule drives each light's scale and the recorded overall level
  auto schedule = std::make_shared<const sim::LightingSchedule>(spec.lighting);
  sim::LightingFunction lighting = [schedule](const std::string& role, double t) {
    return schedule->LevelAt(role, t);
  };
  auto simulation = std::make_unique<sim::Simulation>(world, spec.motion, std::move(crowd),
                                                      spec.fps, spec.cameras, lighting);
  simulation->SetSceneLevel(
      [schedule, scene = world.scene](double t) { return schedule->SceneLevelAt(scene, t); });
  if (spec.camera_model) simulation->SetCameraModel(*spec.camera_model);
  return simulation;
}

}  // namespace ldt::scenarios
