// LDTrack speed: inference frames/s per profile at its resolution (SFEN + ITRN + track manager,
// N_bx box queries and 10 track queries; and the committed small weights on 640x480 frames), peak
// resident memory, and training iterations/s.
// Run: ldtrack_benchmark [--benchmark_filter=Small] ; threads from LDTRACK_THREADS (default 2);
// the *Committed benchmarks time LDTRACK_WEIGHTS (a .pt with its .json) when it is set, else the
// committed weights (so a candidate is timed without swapping files).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "tracker/ldtrack/ld_tracker.h"
#include "tracker/ldtrack/mot_data.h"
#include "tracker/ldtrack/trainer.h"
#include "tracker/ldtrack/training_run.h"
#include "tracker/ldtrack/weights.h"
#include "tracker/runtime/compute_threads.h"

namespace ldt::tracker::ldtrack {
namespace {

int Threads() {
  return ComputeThreadsFromEnv(2);
}

/// The weights the *Committed benchmarks load: $LDTRACK_WEIGHTS when set and not empty, else the
/// committed tracker/ldtrack/weights/small.pt.
std::filesystem::path BenchWeights() {
  const char* env = std::getenv("LDTRACK_WEIGHTS");
  return (env == nullptr || *env == '\0') ? DefaultWeightsPath() : std::filesystem::path(env);
}

/// Runs `load` (which reads BenchWeights()); bad weights (a missing .pt or .json, or one that does
/// not fit) end the program with exit 2 and the loader's message, which names the file.
template <class Load>
void LoadOrExit(Load load) {
  try {
    load();
  } catch (const InputError& e) {
    std::fprintf(stderr, "ldtrack_benchmark: %s\n", e.what());
    std::exit(2);
  }
}

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

cv::Mat Frame(int width, int height, int shift) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(60, 60, 60));
  for (int i = 0; i < 6; ++i) {
    cv::rectangle(img, cv::Rect(width / 8 * i + shift, height / 4, width / 16, height / 2),
                  cv::Scalar(200, 180, 160), cv::FILLED);
  }
  return img;
}

void BM_Inference(benchmark::State& state, const std::string& profile) {
  SetComputeThreads(Threads());
  LdTrackConfig c = LdTrackConfig::Profile(profile);
  c.tracking.sigma_cls = 0.005;  // untrained: keep about ten live tracks so track queries run
  torch::manual_seed(0);
  LdTracker tracker(LdTrackNet(c.model), c, torch::kCPU, 1);
  int frame = 0;
  for (auto _ : state) {
    const cv::Mat img = Frame(c.model.input_width, c.model.input_height, frame % 7);
    FrameInput in{&img, {}, frame++};
    benchmark::DoNotOptimize(tracker.Update(in));
    if (tracker.Manager().Queries().size() > 10) tracker.Reset();
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = PeakRssMb();
  state.counters["threads"] = Threads();
}

// LdTracker::Update on the committed weights, `overrides` replacing their tracking values
void RunCommitted(benchmark::State& state, const TrackManagementOverrides* overrides) {
  SetComputeThreads(Threads());
  std::optional<LdTracker> tracker;
  LoadOrExit([&] { tracker.emplace(BenchWeights(), torch::kCPU, 1, overrides); });
  int frame = 0;
  for (auto _ : state) {
    const cv::Mat img = Frame(640, 480, frame % 7);
    FrameInput in{&img, {}, frame++};
    benchmark::DoNotOptimize(tracker->Update(in));
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = PeakRssMb();
  state.counters["threads"] = Threads();
}

// the committed small weights (or $LDTRACK_WEIGHTS) with their config (inference boxes,
// thresholds, the zoomed crop in every other frame and detection support): the cost of
// `ldtrack run --tracker ldtrack` per camera frame, without rendering
void BM_InferenceCommitted(benchmark::State& state) {
  RunCommitted(state, nullptr);
}

// the same network in one pass per frame: no zoomed crop, no detection support
// (scenarios/configs/ldtrack_single_pass.yaml)
void BM_InferenceCommittedSinglePass(benchmark::State& state) {
  TrackManagementOverrides plain;
  plain.zoom_crop = 0.0;
  plain.support_iou = 0.0;
  plain.birth_ioa = 0.0;  // as the config: its birth rule needs support
  RunCommitted(state, &plain);
}

// one pass plus tracking.zoom_crop 0.5 in every frame: a second network pass over the frame's
// centre
void BM_InferenceCommittedZoomCrop(benchmark::State& state) {
  TrackManagementOverrides zoom;
  zoom.zoom_crop = 0.5;
  zoom.zoom_every = 1;
  zoom.support_iou = 0.0;
  RunCommitted(state, &zoom);
}

// one pass plus the zoomed crop 0.4 in every other frame (zoom_every 2), which averages 1.5
// network passes per frame
void BM_InferenceCommittedZoomEvery2(benchmark::State& state) {
  TrackManagementOverrides zoom;
  zoom.zoom_crop = 0.4;
  zoom.zoom_every = 2;
  zoom.support_iou = 0.0;
  RunCommitted(state, &zoom);
}

// one pass plus detection support (support_iou 0.5, support_frames 15): a second decoder pass per
// frame, without track queries, from the frame's encoding
void BM_InferenceCommittedSupport(benchmark::State& state) {
  TrackManagementOverrides support;
  support.zoom_crop = 0.0;
  support.support_iou = 0.5;
  support.support_frames = 15;
  RunCommitted(state, &support);
}

// the committed settings with the support pass in every other frame only (support_every 2: the
// frames zoom_every 2 zooms)
void BM_InferenceCommittedSupportEvery2(benchmark::State& state) {
  TrackManagementOverrides every2;
  every2.support_every = 2;
  RunCommitted(state, &every2);
}

// Where a committed-weights frame goes: milliseconds per frame in the ResNet, the rest of SFEN
// (input projections and the encoder), ITRN with 200 box and 10 track queries, and the whole
// Infer, on one 640x480 frame (counters are means over the iterations).
void BM_InferenceStagesCommitted(benchmark::State& state) {
  SetComputeThreads(Threads());
  LoadedModel model;
  LoadOrExit([&] { model = LoadWeights(BenchWeights(), torch::kCPU); });
  LdTrackNet& net = model.net;
  net->eval();
  torch::NoGradGuard no_grad;
  const cv::Mat img = Frame(640, 480, 3);
  const torch::Tensor input = net->Preprocess(img, torch::kCPU);
  const int64_t n_box = model.config.model.inference_boxes > 0 ? model.config.model.inference_boxes
                                                               : model.config.model.num_boxes;
  TrackQueries tracks;
  tracks.embeddings = torch::randn({1, 10, model.config.model.hidden_dim});
  tracks.boxes = torch::rand({1, 10, 4}) * 0.3 + 0.2;
  const torch::Tensor boxes = torch::rand({1, n_box, 4}) * 0.5 + 0.25;
  const torch::Tensor t = torch::full({1}, 999.0f);
  std::mt19937_64 rng(1);
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  double backbone = 0, sfen = 0, itrn = 0, infer = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(net->sfen->backbone(input));
    const auto t1 = Clock::now();
    const Memory memory = net->Encode(input);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(net->Decode(memory, boxes, tracks, t));
    const auto t3 = Clock::now();
    benchmark::DoNotOptimize(net->Infer(input, tracks, rng));
    const auto t4 = Clock::now();
    backbone += ms(t0, t1);
    sfen += ms(t1, t2) - ms(t0, t1);
    itrn += ms(t2, t3);
    infer += ms(t3, t4);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["resnet_ms"] = backbone / n;
  state.counters["encoder_ms"] = sfen / n;
  state.counters["itrn_ms"] = itrn / n;
  state.counters["infer_ms"] = infer / n;
  state.counters["threads"] = Threads();
}

void BM_TrainStep(benchmark::State& state, const std::string& profile) {
  SetComputeThreads(Threads());
  LdTrackConfig c = LdTrackConfig::Profile(profile);
  Trainer trainer(c, torch::kCPU);
  SyntheticPairSource source(c);
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(trainer.Step({source.Sample(rng)}).total);
  }
  state.counters["iterations_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = PeakRssMb();
}

BENCHMARK_CAPTURE(BM_Inference, Small, std::string("small"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_InferenceCommitted)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_InferenceCommittedSinglePass)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_InferenceCommittedZoomCrop)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_InferenceCommittedZoomEvery2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_InferenceCommittedSupport)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_InferenceCommittedSupportEvery2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_InferenceStagesCommitted)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK_CAPTURE(BM_Inference, Paper, std::string("paper"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_TrainStep, Small, std::string("small"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(10);
BENCHMARK_CAPTURE(BM_TrainStep, Paper, std::string("paper"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
}  // namespace ldt::tracker::ldtrack

BENCHMARK_MAIN();
