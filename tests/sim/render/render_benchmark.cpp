// Camera-frames per second for render + ground truth at 640x480 in the furniture room with 18
// walking people, with the test bed's fast render defaults and with MuJoCo's default quality.
// Run: ./build/tests/sim/render_benchmark   (not part of ctest)
#include <benchmark/benchmark.h>

#include "robot/robot_model.h"
#include "scenes/scene.h"
#include "sim/crowd/crowd_model.h"
#include "sim/simulation.h"

namespace ldt::sim {
namespace {

std::unique_ptr<Simulation> MakeRoomWith18People(const RenderQuality& quality) {
  WorldSpec w;
  scenes::SceneOptions options;
  options.seed = 3;
  w.scene = scenes::BuildScene("furniture_room", options);
  w.robot = robot::LoadDefaultRobotModel();
  w.quality = quality;
  CrowdSpec crowd;
  for (const char* spawn : {"spawn_west", "spawn_east", "spawn_door"}) {
    PeopleGroupSpec g;
    g.count = 6;
    g.spawn_region = spawn;
    g.goal_region = std::string(spawn) == "spawn_west" ? "goal_east" : "goal_west";
    g.loop = false;
    g.leave_at_end = false;
    crowd.groups.push_back(g);
  }
  std::mt19937_64 rng(5);
  for (int id = 1; id <= 18; ++id) w.people.push_back(PersonSpec{id, RandomAppearance(rng)});
  auto model = MakeCrowdModel(crowd, w.scene, 5);
  robot::BaseMotionSpec motion;
  robot::RotationInPlaceMotion rotation;  // sweep the cameras over the room
  rotation.yaw_rate_radps = 0.3;
  motion.pattern = rotation;
  return std::make_unique<Simulation>(w, motion, std::move(model), 30.0,
                                      std::vector<std::string>{"front", "left", "back", "right"},
                                      nullptr);
}

void RunRender(benchmark::State& state, const RenderQuality& quality) {
  auto sim = MakeRoomWith18People(quality);
  sim->AdvanceTo(30);
  int frame = 30;
  int64_t camera_frames = 0, people = 0;
  for (auto _ : state) {
    sim->AdvanceTo(++frame);
    const auto cameras = sim->RenderCameras(true);
    for (const auto& c : cameras) people += static_cast<int64_t>(c.people.size());
    camera_frames += static_cast<int64_t>(cameras.size());
  }
  state.counters["camera_frames_per_s"] =
      benchmark::Counter(static_cast<double>(camera_frames), benchmark::Counter::kIsRate);
  state.counters["people_in_view"] =
      static_cast<double>(people) / static_cast<double>(camera_frames);
}

void BM_RenderGroundTruthFastDefaults(benchmark::State& state) {
  RunRender(state, RenderQuality{});
}
void BM_RenderGroundTruthMujocoDefaults(benchmark::State& state) {
  RunRender(state, RenderQuality::MujocoDefaults());
}
void BM_RenderGroundTruthFastWithShadows(benchmark::State& state) {
  RenderQuality q;
  q.shadows = true;
  RunRender(state, q);
}

BENCHMARK(BM_RenderGroundTruthFastDefaults)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);
BENCHMARK(BM_RenderGroundTruthFastWithShadows)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);
BENCHMARK(BM_RenderGroundTruthMujocoDefaults)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);

}  // namespace
}  // namespace ldt::sim

BENCHMARK_MAIN();
