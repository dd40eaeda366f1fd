// Crowd step cost at 10, 50 and 200 agents on the conference floor (18 m x 12 m, people looping on
// eight crossing lines, so density grows with the count), one 1/30 s frame per iteration.
#include <benchmark/benchmark.h>

#include "sim/crowd/social_force.h"

namespace {

void BM_CrowdStep(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  const ldt::scenes::SceneDescription scene =
      ldt::scenes::BuildScene("conference_floor", ldt::scenes::SceneOptions{});
  ldt::sim::CrowdSpec spec;
  // eight loops criss-crossing the floor between the furniture, people spread along them
  const ldt::sim::FloorPoint loops[8][2] = {
      {{-7.5, 0.0}, {7.5, 0.0}},   {{7.5, 0.6}, {-7.5, 0.6}},   {{-7.5, 4.5}, {7.5, 4.8}},
      {{7.5, -4.6}, {-7.5, -4.6}}, {{-7.8, -4.5}, {-7.8, 4.5}}, {{7.8, 4.5}, {7.8, -4.5}},
      {{-2.5, -5.0}, {2.5, 5.0}},  {{2.5, -5.0}, {-2.5, 5.0}}};
  for (int g = 0; g < 8; ++g) {
    ldt::sim::PeopleGroupSpec group;
    group.count = agents / 8 + (g < agents % 8 ? 1 : 0);
    if (group.count == 0) continue;
    group.spawn_point = loops[g][0];
    group.spawn_interval = 0.6;
    group.waypoints = {loops[g][1], loops[g][0]};
    group.loop = true;
    spec.groups.push_back(group);
  }
  ldt::sim::SocialForceModel model(spec, scene, 1);
  ldt::sim::RobotFloorState robot;
  robot.x = 0.0;
  robot.y = -4.5;
  // warm up until everyone has entered and spread out
  for (int frame = 0; frame < 60 * 30; ++frame) model.Step(1.0 / 30, robot);
  for (auto _ : state) {
    model.Step(1.0 / 30, robot);
    benchmark::DoNotOptimize(model.Agents().data());
  }
  state.counters["agents"] = agents;
  state.counters["us_per_agent"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * agents,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CrowdStep)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
