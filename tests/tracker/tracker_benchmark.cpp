// Speed of the baseline trackers with 20 detections per frame (targets: SORT and ByteTrack
// >= 5,000 frames/s, DeepSORT with precomputed embeddings >= 1,000 frames/s) and of the ReidNet
// CNN per batch of 20 crops (2 threads). Run: build/tests/tracker/tracker_benchmark
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <random>

#include "tests/tracker/synthetic_sequence.h"
#include "tracker/factory/tracker_factory.h"
#include "tracker/reid/reid_net.h"
#include "tracker/runtime/compute_threads.h"

namespace {

using namespace ldt::tracker;

constexpr int kPeople = 20;
constexpr int kFrames = 600;

// 20 people on a 5 x 4 grid walking at up to 2 px/frame, each with its own 128-D appearance
std::vector<std::vector<Detection>> MakeSequence(bool with_embeddings) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(-2.0, 2.0);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<testing::LinearPerson> people;
  for (int k = 0; k < kPeople; ++k) {
    testing::LinearPerson p{k + 1,
                            Box{60.0 + 300.0 * (k % 5), 60.0 + 250.0 * (k / 5), 50, 120},
                            speed(rng),
                            speed(rng) * 0.3,
                            {}};
    if (with_embeddings)
      for (int d = 0; d < 128; ++d) p.embedding.push_back(normal(rng));
    people.push_back(p);
  }
  std::vector<std::vector<Detection>> frames;
  for (int f = 0; f < kFrames; ++f) {
    std::vector<Detection> dets = testing::PeopleDetections(people, f, 0.8);
    for (Detection& d : dets) {
      d.score = 0.45 + 0.5 * ((d.box.left > 0 ? int(d.box.left) : 0) % 10) / 10.0;  // mixed scores
      for (float& v : d.embedding) v += 0.1f * normal(rng);
    }
    frames.push_back(std::move(dets));
  }
  return frames;
}

void RunTracker(benchmark::State& state, const std::string& name, bool embeddings) {
  const auto frames = MakeSequence(embeddings);
  auto tracker = MakeTracker(name, TrackerConfigs{});
  size_t f = 0;
  FrameInput in;
  for (auto _ : state) {
    if (f == frames.size()) {
      f = 0;
      tracker->Reset();
    }
    in.detections = frames[f];
    in.frame_index = static_cast<int>(f++);
    benchmark::DoNotOptimize(tracker->Update(in));
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SortUpdate20(benchmark::State& state) {
  RunTracker(state, "sort", false);
}
void BM_ByteTrackUpdate20(benchmark::State& state) {
  RunTracker(state, "bytetrack", false);
}
void BM_DeepSortUpdate20PrecomputedEmbeddings(benchmark::State& state) {
  RunTracker(state, "deepsort", true);
}

void BM_ReidNetBatch20(benchmark::State& state) {
  SetComputeThreads(2);
  torch::manual_seed(1);
  ReidNetEmbedder embedder{ReidNet(), torch::kCPU};
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, 0, 255);
  std::vector<Box> boxes;
  for (int k = 0; k < kPeople; ++k) boxes.push_back(Box{20.0 + 28 * k, 100.0 + 5 * k, 40, 110});
  for (auto _ : state) benchmark::DoNotOptimize(embedder.Embed(image, boxes));
  state.counters["crops/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kPeople,
                                                 benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_SortUpdate20);
BENCHMARK(BM_ByteTrackUpdate20);
BENCHMARK(BM_DeepSortUpdate20PrecomputedEmbeddings);
BENCHMARK(BM_ReidNetBatch20)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
