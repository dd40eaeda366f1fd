// Speed target of the evaluator: every metric (CLEAR, Identity, HOTA, Count) on one sequence of
// 10,000 frames with 20 objects per frame; target <= 2 s and <= 500 MB (peak RSS via /usr/bin/time -v).
#include <benchmark/benchmark.h>

#include <random>
#include <sstream>

#include "scenarios/metrics/mot_file.h"
#include "scenarios/metrics/preprocessing.h"
#include "scenarios/metrics/sequence_metrics.h"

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
      g << f << "," << p + 1 << "," << x[p] << "," << y[p] << "," << w[p] << "," << 2.5 * w[p] << ",1,1,1\n";
      if (unit(rng) < 0.05) continue;
      const int track = p + 1 + 1000 * ((f + 37 * p) / 500);
      r << f << "," << track << "," << x[p] + jitter(rng) << "," << y[p] + jitter(rng) << "," << w[p] << ","
        << 2.5 * w[p] << ",1,-1,-1,-1\n";
    }
    r << f << "," << 999999 << "," << 1000 * unit(rng) << ",800,50,120,1,-1,-1,-1\n";
  }
  *gt = g.str();
  *res = r.str();
}

struct Texts {
  std::string gt, res;
  Texts() { MakeTexts(&gt, &res); }
};
const Texts& SequenceTexts() {
  static const Texts texts;
  return texts;
}
const std::string& GtText() { return SequenceTexts().gt; }
const std::string& ResText() { return SequenceTexts().res; }

// parse + preprocess + all metrics, as `ldtrack eval` does for one sequence
void BM_ParseAndEvaluateAll(benchmark::State& state) {
  const std::string& gt_text = GtText();
  const std::string& res_text = ResText();
  for (auto _ : state) {
    using namespace ldt::metrics;
    const MotFile gt = ParseMotText(gt_text, "gt.txt", MotFileKind::kGroundTruth);
    const MotFile res = ParseMotText(res_text, "res.txt", MotFileKind::kResult);
    const SequenceData data = PreprocessSequence(gt, res, kFrames, Benchmark::kMOT17, "bench");
    ClearDetail detail;
    const SequenceMetrics m = EvaluateSequence(data, &detail);
    benchmark::DoNotOptimize(m.clear.MOTA);
    state.counters["MOTA"] = m.clear.MOTA;
    state.counters["IDF1"] = m.identity.IDF1;
  }
}
BENCHMARK(BM_ParseAndEvaluateAll)->Unit(benchmark::kMillisecond)->Iterations(3);

// the metrics alone on preprocessed data
void BM_MetricsOnly(benchmark::State& state) {
  using namespace ldt::metrics;
  const MotFile gt = ParseMotText(GtText(), "gt.txt", MotFileKind::kGroundTruth);
  const MotFile res = ParseMotText(ResText(), "res.txt", MotFileKind::kResult);
  const SequenceData data = PreprocessSequence(gt, res, kFrames, Benchmark::kMOT17, "bench");
  for (auto _ : state) {
    const SequenceMetrics m = EvaluateSequence(data);
    benchmark::DoNotOptimize(m.hota.HOTA[0]);
  }
}
BENCHMARK(BM_MetricsOnly)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
