#include "scenarios/tune/tune_run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/progress_bar.h"
#include "common/text.h"
#include "metrics/evaluation.h"
#include "motchallenge/mot_writer.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/regress/regress.h"
#include "scenarios/run/frame_detector.h"
#include "scenarios/tune/tune_cache.h"
#include "tracker/factory/tracker_factory.h"
#include "tracker/ldtrack/ld_tracker.h"
#include "tracker/ldtrack/weights.h"
#include "tracker/runtime/compute_device.h"
#include "tracker/runtime/compute_threads.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;
namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// LDTrack's network, loaded once per tune run (empty for the baselines)
struct LdModel {
  tracker::ldtrack::LdTrackConfig config;
  tracker::ldtrack::LdTrackNet net{nullptr};
};

std::unique_ptr<tracker::Tracker> BuildTracker(const std::string& name, const RunConfig& config,
                                               uint64_t seed, const LdModel& model) {
  if (name == "ldtrack") {
    tracker::ldtrack::LdTrackConfig c = model.config;
    c.tracking = config.ldtrack.ApplyTo(model.config.tracking);
    return std::make_unique<tracker::ldtrack::LdTracker>(model.net, c, tracker::ComputeDevice(),
                                                         seed);
  }
  return tracker::MakeTracker(name, config.trackers);
}

// the tracker on every cached sequence; result files into `work`, inputs for the evaluator back
std::vector<metrics::SequenceInput> TrackScenario(const CachedScenario& c, const std::string& name,
                                                  const RunConfig& config, const fs::path& work,
                                                  const LdModel& model) {
  std::vector<metrics::SequenceInput> inputs;
  std::unique_ptr<tracker::Tracker> t = BuildTracker(name, config, c.seed, model);
  auto* ld = dynamic_cast<tracker::ldtrack::LdTracker*>(t.get());
  for (const CachedSequence& seq : c.sequences) {
    t->Reset();
    std::string rows;
    for (size_t f = 0; f < seq.detections.size(); ++f) {
      tracker::FrameInput input;
      input.image = seq.images.empty() ? nullptr : &seq.images[f];
      input.detections = seq.detections[f];
      input.frame_index = static_cast<int>(f);
      const tracker::ldtrack::Memory* crop =
          f < seq.crop_memories.size() && seq.crop_memories[f].tokens.defined()
              ? &seq.crop_memories[f]
              : nullptr;
      const std::vector<tracker::Track> tracks =
          ld != nullptr && !seq.memories.empty()
              ? ld->UpdateFromMemory(seq.memories[f], seq.desc.width, seq.desc.height,
                                     static_cast<int>(f), crop, &seq.motion_frames[f])
              : t->Update(input);
      for (const tracker::Track& track : tracks)
        mot::AppendResultRow(&rows, static_cast<int>(f) + 1, track.id, track.box, track.score);
    }
    const fs::path result = work / (seq.desc.name + ".txt");
    WriteFileAtomic(result, rows);
    metrics::SequenceInput in;
    in.name = seq.desc.name;
    in.gt_file = mot::GroundTruthPath(c.gt_root / seq.desc.name);
    in.result_file = result;
    in.seqinfo = mot::SeqInfoPath(c.gt_root / seq.desc.name);
    inputs.push_back(in);
  }
  return inputs;
}

}  // namespace

std::vector<std::string> TuneMetricNames() {
  return {"MOTA", "IDF1", "HOTA"};
}
std::vector<std::string> TuneColumns() {
  return {"HOTA", "MOTA", "IDF1", "MOTP", "IDSW", "FP", "FN"};
}

double RoundMetric(const std::string& column, double value) {
  if (column == "IDSW" || column == "FP" || column == "FN")
    return static_cast<double>(std::llround(value));
  return std::stod(FormatFixed(value, 6));
}

void CheckTuneOptions(const TuneOptions& o) {
  if (o.scenarios.empty() && o.data.empty())
    throw InputError("give at least one SCENARIO or --data DIR");
  if (!o.scenarios.empty() && !o.data.empty())
    throw InputError("give either SCENARIO files or --data DIR, not both");
  CheckDetectorOptions(o.detector, o.data.empty(), o.min_score);
  metrics::ParseBenchmark(o.benchmark);
  const auto metrics = TuneMetricNames();
  if (std::find(metrics.begin(), metrics.end(), o.metric) == metrics.end())
    throw InputError("--metric " + o.metric + ": expected MOTA, IDF1 or HOTA");
  CheckGrid(o.tracker, o.axes, RunConfig{});
  if (o.out.empty()) throw InputError("give -o OUT");
  for (size_t i = 0; i < o.scenarios.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (o.scenarios[i].name == o.scenarios[j].name)
        throw InputError("scenario " + o.scenarios[i].name +
                         " is given twice (sequence names would collide)");
}

namespace {

// the result's description of the run (before any point is evaluated)
TuneResult DescribeTune(const TuneOptions& o) {
  TuneResult r;
  r.tracker = o.tracker;
  r.detector = o.tracker == "ldtrack" ? "ldtrack" : o.detector;
  r.metric = o.metric;
  r.axes = o.axes;
  r.shard = o.shard.Text();
  r.grid_size = GridSize(o.axes);
  for (const ScenarioSpec& s : o.scenarios)
    r.scenarios.push_back(s.name + "@" + std::to_string(s.seed));
  if (!o.data.empty()) r.scenarios.push_back("data:" + o.data.string());
  return r;
}

// capture: frames, ground truth, detections (+ embeddings), images for LDTrack, per scenario
// (and the --data dataset); adds the time taken to *seconds
std::vector<CachedScenario> CaptureAll(const TuneOptions& o, const RunConfig& defaults,
                                       const CaptureOptions& capture, double* seconds) {
  const auto start = Clock::now();
  const fs::path cache = o.out / "cache";
  std::vector<CachedScenario> cached;
  for (const ScenarioSpec& s : o.scenarios)
    cached.push_back(CaptureScenario(s, defaults, capture,
                                     cache / (s.name + "-s" + std::to_string(s.seed)) / "gt"));
  if (!o.data.empty())
    cached.push_back(
        CaptureDataset(o.data, o.max_frames, o.cameras, defaults, capture, cache / "data" / "gt"));
  *seconds += Since(start);
  return cached;
}

// the LDTrack network of --ldtrack-weights (or the committed one), in eval mode
LdModel LoadLdModel(const TuneOptions& o) {
  tracker::SetComputeThreads(tracker::ComputeThreadsFromEnv(1));  // as ldtrack run
  tracker::ldtrack::LoadedModel loaded = tracker::ldtrack::LoadWeights(
      tracker::ldtrack::WeightsOrDefault(o.ldtrack_weights), tracker::ComputeDevice());
  LdModel model;
  model.config = loaded.config;
  model.net = loaded.net;
  model.net->eval();
  return model;
}

// whether the grid gives parameter `name` more than one value
bool Varies(const std::vector<GridAxis>& axes, const std::string& name) {
  return std::any_of(axes.begin(), axes.end(),
                     [&](const GridAxis& a) { return a.name == name && a.values.size() > 1; });
}

// LDTrack: SFEN once per frame (the images are replaced by their memories), and with
// tracking.zoom_crop once more on the crop of every frame that `model`'s zoom_every zooms (of
// every frame with `every_frame`, when the grid varies zoom_every); each frame kept small and grey
// for the camera-motion estimate (19 kB, so whether or not a point uses it); the decoder, the
// motion estimate and the track manager run per point
void EncodeFrames(const LdModel& model, bool every_frame, std::vector<CachedScenario>* cached) {
  const bool crop = model.config.tracking.zoom_crop > 0.0;
  for (CachedScenario& c : *cached) {
    tracker::ldtrack::LdTracker encoder(model.net, model.config, tracker::ComputeDevice(), c.seed);
    for (CachedSequence& seq : c.sequences) {
      for (size_t f = 0; f < seq.images.size(); ++f) {
        seq.motion_frames.push_back(encoder.PrepareMotionFrame(seq.images[f]));
        seq.memories.push_back(encoder.Encode(seq.images[f]));
        if (!crop) continue;
        const bool zoomed = every_frame || encoder.ZoomsFrame(static_cast<int>(f));
        seq.crop_memories.push_back(zoomed ? encoder.EncodeZoomedCrop(seq.images[f])
                                           : tracker::ldtrack::Memory{});
      }
      seq.images.clear();
    }
  }
}

// one grid point: the tracker on the cached inputs, then the evaluator
TuneRow EvaluatePoint(const TuneOptions& o, size_t point, const RunConfig& defaults,
                      const std::vector<CachedScenario>& cached, const LdModel& model) {
  TuneRow row;
  row.point = point;
  row.values = GridPointValues(o.axes, row.point);
  const RunConfig config = ApplyGridPoint(defaults, o.tracker, o.axes, row.values);
  std::vector<metrics::SequenceInput> inputs;
  for (const CachedScenario& c : cached) {
    auto in = TrackScenario(c, o.tracker, config, o.out / ".work", model);
    inputs.insert(inputs.end(), in.begin(), in.end());
  }
  metrics::EvalOptions eval;
  eval.benchmark = metrics::ParseBenchmark(o.benchmark);
  const metrics::EvaluationReport report = metrics::Evaluate(inputs, eval, o.tracker);
  for (const std::string& col : TuneColumns())
    row.metrics[col] = RoundMetric(col, MetricValue(report.combined, col));
  return row;
}

}  // namespace

TuneResult RunTune(const TuneOptions& o) {
  CheckTuneOptions(o);
  TuneResult r = DescribeTune(o);
  const std::vector<size_t> points = ShardItems(r.grid_size, o.shard);
  if (points.empty()) return r;

  // the detector's settings: defaults, with the LDTrack weights asked for (as `ldtrack run`)
  RunConfig defaults;
  defaults.trackers.ldtrack_weights = o.ldtrack_weights.string();
  CaptureOptions capture;
  capture.detector = o.detector;
  capture.keep_images = o.tracker == "ldtrack";
  capture.embed = o.tracker == "deepsort";
  capture.progress = o.progress;
  capture.min_score = o.min_score;
  std::vector<CachedScenario> cached;
  const LdModel model = o.tracker == "ldtrack" ? LoadLdModel(o) : LdModel{};
  if (o.cache) {
    cached = CaptureAll(o, defaults, capture, &r.capture_seconds);
    // a grid over several zoom_crop values cuts a different crop per point, so those points
    // keep the images; otherwise every point crops as point 0 does
    if (o.tracker == "ldtrack" && !Varies(o.axes, "zoom_crop")) {
      const auto start = Clock::now();
      LdModel encoder = model;
      encoder.config.tracking =
          ApplyGridPoint(defaults, o.tracker, o.axes, GridPointValues(o.axes, points.front()))
              .ldtrack.ApplyTo(model.config.tracking);
      EncodeFrames(encoder, Varies(o.axes, "zoom_every"), &cached);
      r.encode_seconds = Since(start);
    }
  }

  ProgressBar bar("tune " + o.tracker + " (" + std::to_string(points.size()) + " points)",
                  static_cast<int64_t>(points.size()), "points/s");
  for (size_t n = 0; n < points.size(); ++n) {
    if (!o.cache) cached = CaptureAll(o, defaults, capture, &r.capture_seconds);
    const auto start = Clock::now();
    r.rows.push_back(EvaluatePoint(o, points[n], defaults, cached, model));
    r.tracking_seconds += Since(start);
    if (o.progress)
      bar.Update(static_cast<int64_t>(n + 1),
                 o.metric + " " + FormatFixed(r.rows.back().metrics[o.metric], 3));
  }
  if (o.progress) bar.Finish();
  fs::remove_all(o.out / ".work");
  return r;
}

const TuneRow& BestRow(const TuneResult& r) {
  LDT_CHECK(!r.rows.empty(), "no grid points evaluated");
  const TuneRow* best = &r.rows.front();
  for (const TuneRow& row : r.rows) {
    const double v = row.metrics.at(r.metric), b = best->metrics.at(r.metric);
    if (v > b || (v == b && row.point < best->point)) best = &row;
  }
  return *best;
}

}  // namespace ldt::scenarios
