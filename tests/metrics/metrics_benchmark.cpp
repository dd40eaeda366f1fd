// Speed targets of the evaluator: every metric (CLEAR, Identity, HOTA, Count) on one sequence of
// 10,000 frames.
// - BM_ParseAndEvaluateAll: 20 objects per frame, 20 gt ids in all (target <= 2 s, <= 500 MB).
// - BM_ManyIds/N: N frames of people who come and go (about 20 in view, each for about 200
//   frames: ~N/10 gt ids) and a tracker that fragments them (~3 tracker ids per person) plus short
//   false tracks, as in a long robot log or a MOT20-like crowd. Target at N = 10,000: <= 0.3 s
//   and <= 100 MB; N = 20,000 shows the growth is linear.
// peak_MB is the process's peak resident memory during the timed loop (the counter is reset
// through /proc/self/clear_refs before it), inputs included. It also counts what earlier benchmarks
// left resident (the 20-id texts are static), so measure it alone:
//   metrics_benchmark --benchmark_filter=ManyIds
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "metrics/preprocessing.h"
#include "metrics/sequence_metrics.h"
#include "motchallenge/mot_file.h"

namespace {

constexpr int kFrames = 10000;
constexpr int kObjects = 20;

// 20 people on a 1920x1080 image for the whole sequence; the "tracker" jitters boxes, misses 5 %,
// adds 1 false positive per frame and switches a person's id every 500 frames
void MakeTexts(std::string* gt, std::string* res) {
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> jitter(0.0, 3.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::ostringstream g, r;
  g.precision(8);
  r.precision(8);
  std::vector<double> x(kObjects), y(kObjects), vx(kObjects), w(kObjects);
  for (int p = 0; p < kObjects; ++p) {
    x[p] = 90.0 * p;
    y[p] = 200 + 20 * (p % 5);
    vx[p] = (p % 2 ? 1 : -1) * (0.5 + unit(rng));
    w[p] = 40 + 2 * p;
  }
  for (int f = 1; f <= kFrames; ++f) {
    for (int p = 0; p < kObjects; ++p) {
      x[p] += vx[p];
      if (x[p] < 0 || x[p] > 1850) vx[p] = -vx[p];
      g << f << "," << p + 1 << "," << x[p] << "," << y[p] << "," << w[p] << "," << 2.5 * w[p]
        << ",1,1,1\n";
      if (unit(rng) < 0.05) continue;
      const int track = p + 1 + 1000 * ((f + 37 * p) / 500);
      r << f << "," << track << "," << x[p] + jitter(rng) << "," << y[p] + jitter(rng) << ","
        << w[p] << "," << 2.5 * w[p] << ",1,-1,-1,-1\n";
    }
    r << f << "," << 999999 << "," << 1000 * unit(rng) << ",800,50,120,1,-1,-1,-1\n";
  }
  *gt = g.str();
  *res = r.str();
}

// people arrive at 0.1 per frame and stay 100-300 frames, walking across a 1920 x 1080 image;
// the tracker misses 5 %, jitters boxes by 3 px, starts a new id for a person with probability
// 1/70 per frame, and adds one false track per frame that changes id every 10 frames
void MakeManyIdTexts(int frames, std::string* gt, std::string* res) {
  std::mt19937_64 rng(4242);
  std::normal_distribution<double> jitter(0.0, 3.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Person {
    int first = 0, last = 0, track = 0;
    double x = 0, y = 0, vx = 0, vy = 0, w = 0;
  };
  std::vector<Person> people;
  int next_track = 1;
  std::poisson_distribution<int> arrivals(0.1);
  for (int f = 1; f <= frames; ++f) {
    for (int n = arrivals(rng); n > 0; --n) {
      Person p;
      p.first = f;
      p.last = f + std::uniform_int_distribution<int>(100, 300)(rng);
      p.x = 1800 * unit(rng);
      p.y = 100 + 700 * unit(rng);
      p.vx = 4 * unit(rng) - 2;
      p.vy = 0.4 * unit(rng) - 0.2;
      p.w = 30 + 40 * unit(rng);
      p.track = next_track++;
      people.push_back(p);
    }
  }
  // rows in frame order
  std::ostringstream g, r;
  g.precision(7);
  r.precision(7);
  for (int f = 1; f <= frames; ++f) {
    for (size_t i = 0; i < people.size(); ++i) {
      Person& p = people[i];
      if (f < p.first || f > p.last) continue;
      p.x = std::clamp(p.x + p.vx, 0.0, 1880.0);
      p.y = std::clamp(p.y + p.vy, 0.0, 900.0);
      g << f << "," << i + 1 << "," << p.x << "," << p.y << "," << p.w << "," << 2.5 * p.w
        << ",1,1,1\n";
      if (unit(rng) < 1.0 / 70) p.track = next_track++;
      if (unit(rng) < 0.05) continue;
      r << f << "," << p.track << "," << p.x + jitter(rng) << "," << p.y + jitter(rng) << "," << p.w
        << "," << 2.5 * p.w << ",1,-1,-1,-1\n";
    }
    r << f << "," << 10000000 + f / 10 << "," << 1800 * unit(rng) << "," << 900 * unit(rng)
      << ",50,120,1,-1,-1,-1\n";
  }
  *gt = g.str();
  *res = r.str();
}

// peak resident memory since the last reset, MB (Linux: VmHWM), or -1 where unavailable
double PeakRssMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1.0;
}
// returns freed heap pages to the system first, so the peak counts what the timed code holds
void ResetPeakRss() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
}

struct Texts {
  std::string gt, res;
  Texts() { MakeTexts(&gt, &res); }
};
const Texts& SequenceTexts() {
  static const Texts texts;
  return texts;
}
const std::string& GtText() {
  return SequenceTexts().gt;
}
const std::string& ResText() {
  return SequenceTexts().res;
}

// parse + preprocess + all metrics, as `ldtrack eval` does for one sequence
void BM_ParseAndEvaluateAll(benchmark::State& state) {
  const std::string& gt_text = GtText();
  const std::string& res_text = ResText();
  for (auto _ : state) {
    using namespace ldt::metrics;
    const ldt::mot::MotFile gt =
        ldt::mot::ParseMotText(gt_text, "gt.txt", ldt::mot::MotFileKind::kGroundTruth);
    const ldt::mot::MotFile res =
        ldt::mot::ParseMotText(res_text, "res.txt", ldt::mot::MotFileKind::kResult);
    const SequenceData data = PreprocessSequence(gt, res, kFrames, Benchmark::kMOT17, "bench");
    ClearDetail detail;
    const SequenceMetrics m = EvaluateSequence(data, &detail);
    benchmark::DoNotOptimize(m.clear.MOTA);
    state.counters["MOTA"] = m.clear.MOTA;
    state.counters["IDF1"] = m.identity.IDF1;
  }
}
BENCHMARK(BM_ParseAndEvaluateAll)->Unit(benchmark::kMillisecond)->Iterations(3);

// parse + preprocess + all metrics on N frames with many ids (see the file comment)
void BM_ManyIds(benchmark::State& state) {
  using namespace ldt::metrics;
  const int frames = static_cast<int>(state.range(0));
  std::string gt_text, res_text;
  MakeManyIdTexts(frames, &gt_text, &res_text);
  ResetPeakRss();
  for (auto _ : state) {
    const ldt::mot::MotFile gt =
        ldt::mot::ParseMotText(gt_text, "gt.txt", ldt::mot::MotFileKind::kGroundTruth);
    const ldt::mot::MotFile res =
        ldt::mot::ParseMotText(res_text, "res.txt", ldt::mot::MotFileKind::kResult);
    const SequenceData data = PreprocessSequence(gt, res, frames, Benchmark::kMOT15, "many-ids");
    const SequenceMetrics m = EvaluateSequence(data);
    benchmark::DoNotOptimize(m.clear.MOTA);
    state.counters["gt_rows"] = static_cast<double>(gt.rows.size());
    state.counters["res_rows"] = static_cast<double>(res.rows.size());
    state.counters["gt_ids"] = data.num_gt_ids;
    state.counters["tracker_ids"] = data.num_tracker_ids;
    state.counters["MOTA"] = m.clear.MOTA;
    state.counters["IDF1"] = m.identity.IDF1;
    state.counters["HOTA"] = AlphaMean(m.hota.HOTA);
  }
  state.counters["peak_MB"] = PeakRssMb();
  if (const char* dir = std::getenv("LDTRACK_BENCH_WRITE")) {  // the files, for TrackEval
    std::ofstream(std::string(dir) + "/gt-" + std::to_string(frames) + ".txt") << gt_text;
    std::ofstream(std::string(dir) + "/res-" + std::to_string(frames) + ".txt") << res_text;
  }
}
BENCHMARK(BM_ManyIds)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond)->Iterations(3);

// the metrics alone on preprocessed data
void BM_MetricsOnly(benchmark::State& state) {
  using namespace ldt::metrics;
  const ldt::mot::MotFile gt =
      ldt::mot::ParseMotText(GtText(), "gt.txt", ldt::mot::MotFileKind::kGroundTruth);
  const ldt::mot::MotFile res =
      ldt::mot::ParseMotText(ResText(), "res.txt", ldt::mot::MotFileKind::kResult);
  const SequenceData data = PreprocessSequence(gt, res, kFrames, Benchmark::kMOT17, "bench");
  for (auto _ : state) {
    const SequenceMetrics m = EvaluateSequence(data);
    benchmark::DoNotOptimize(m.hota.HOTA[0]);
  }
}
BENCHMARK(BM_MetricsOnly)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
