// Generation speed of the R-CPC set 3 scenario (poster room, up to 18 people in a frame) at
// 640x480, four cameras: render + ground truth + camera model + MOTChallenge writing, in
// camera-frames per second, with and without shadows. Not a ctest: run
//   ./build-NAME/tests/scenarios/suite/generation_benchmark
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>

#include "scenarios/generate/generate_dataset.h"
#include "scenarios/scenario/scenario_loader.h"

namespace ldt::scenarios {
namespace {
namespace fs = std::filesystem;

void BM_GenerateRcpc3(benchmark::State& state) {
  ScenarioSpec spec = LoadScenarioFile(
      (fs::path(LDTRACK_SOURCE_DIR) / "scenarios" / "suite" / "rcpc3_poster_room.yaml").string());
  spec.quality.shadows = state.range(0) != 0;
  spec.frames = 30;
  const fs::path out = fs::temp_directory_path() / ("ldt_gen_bench_" + std::to_string(::getpid()));
  GenerateOptions options;
  options.out = out;
  options.existing = ExistingOutput::kForce;
  options.progress = false;
  double camera_frames = 0, seconds = 0;
  for (auto _ : state) {
    const GenerateSummary summary = GenerateDataset(spec, options);
    camera_frames += summary.frames_rendered * summary.cameras;
    seconds += summary.seconds;
  }
  fs::remove_all(out);
  state.counters["camera_frames_per_s"] = seconds > 0 ? camera_frames / seconds : 0.0;
  state.SetLabel(spec.quality.shadows ? "shadows on" : "shadows off");
}
BENCHMARK(BM_GenerateRcpc3)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace ldt::scenarios

BENCHMARK_MAIN();
