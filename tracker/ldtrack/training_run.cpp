#include "tracker/ldtrack/training_run.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/line_chart.h"
#include "common/progress_bar.h"
#include "common/text.h"
#include "tracker/ldtrack/mot_data.h"
#include "tracker/ldtrack/trainer.h"
#include "tracker/ldtrack/weights.h"
#include "tracker/runtime/compute_device.h"
#include "tracker/runtime/compute_threads.h"

namespace ldt::tracker::ldtrack {
namespace fs = std::filesystem;

fs::path CheckpointPathFor(const fs::path& model) {
  fs::path p = model;
  return p.replace_extension(".ckpt");
}
fs::path LossCsvPathFor(const fs::path& model) {
  fs::path p = model;
  return p.replace_extension(".loss.csv");
}
fs::path LossPlotPathFor(const fs::path& model) {
  fs::path p = model;
  return p.replace_extension(".loss.png");
}

std::vector<unsigned char> PlotLoss(const std::vector<std::pair<int64_t, double>>& points) {
  LineSeries loss{"loss", {}, {}};
  for (const auto& [step, value] : points) {
    loss.x.push_back(static_cast<double>(step));
    loss.y.push_back(value);
  }
  LineChartSpec spec;
  spec.title = "LDTrack training loss";
  spec.x_label = "step";
  spec.width = 800;
  spec.height = 450;
  spec.markers = false;
  return LineChartPng(spec, {loss});
}

LdTrackConfig ResolveTrainingConfig(const TrainRunOptions& options, std::string* source) {
  LdTrackConfig config = options.config;
  if (source != nullptr) source->clear();
  if (options.keep_inference_settings) {
    std::vector<fs::path> candidates{ConfigPathFor(options.output)};
    if (options.init_from && !options.resume)
      candidates.push_back(ConfigPathFor(*options.init_from));
    if (options.resume) {
      fs::path beside = *options.resume;
      candidates.push_back(beside.replace_extension(".json"));
    }
    for (const fs::path& json : candidates) {
      if (!fs::exists(json)) continue;
      LdTrackConfig kept;
      try {
        kept = ConfigFromJson(nlohmann::json::parse(ReadFile(json)));
      } catch (const nlohmann::json::exception& e) {
        throw InputError(json.string() + ": invalid LDTrack config: " + e.what());
      }
      if (kept.model.profile != config.model.profile) continue;
      config = WithInferenceSettingsOf(config, kept);
      if (source != nullptr) *source = json.string();
      break;
    }
  }
  config.tracking = options.inference_overrides.ApplyTo(config.tracking);
  if (options.inference_boxes) config.model.inference_boxes = *options.inference_boxes;
  config.Validate();
  return config;
}

namespace {

// the training pairs: synthetic rectangles or the MOTChallenge sequences under options.data
std::unique_ptr<PairSource> OpenTrainingData(const TrainRunOptions& options,
                                             const LdTrackConfig& config) {
  if (options.synthetic) return std::make_unique<SyntheticPairSource>(config);
  if (options.data.empty()) throw InputError("ldtrack train: --data needs at least one folder");
  auto mot = std::make_unique<MotPairSource>(FindMotSequences(options.data), config);
  if (!options.quiet) {
    std::cerr << "training data: " << mot->FrameCount() << " frames";
    if (config.train.overlap_weight > 0.0)
      std::cerr << " (" << mot->OverlapFrameCount()
                << " with people overlapping at IoU >= " << config.train.overlap_iou
                << ", drawn with weight " << 1.0 + config.train.overlap_weight << ")";
    std::cerr << "\n";
  }
  return mot;
}

// MODEL.loss.csv and MODEL.loss.png: one row per log_every steps (means over the window)
class LossLog {
 public:
  /// Keeps the rows of an existing log up to `step` (a resumed run continues it).
  void KeepUpTo(const fs::path& csv, int64_t step) {
    if (!fs::exists(csv)) return;
    std::istringstream in(ReadFile(csv));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const auto f = Split(line, ',');
      if (f.size() < 2) continue;
      const auto s = ParseInt(f[0]);
      const auto v = ParseDouble(f[1]);
      if (!s || !v || *s > step) continue;
      rows_.push_back(line);
      curve_.emplace_back(*s, *v);
    }
  }
  /// Adds the window's means (`n` steps) at `step`, `seconds` into the run; returns the mean loss.
  double Add(int64_t step, const StepLoss& window, int count, double seconds) {
    const double n = count;  // a double: some StepLoss fields are counts
    const double mean = window.total / n;
    std::ostringstream row;
    row << step << "," << std::setprecision(6) << mean << "," << window.classification / n << ","
        << window.l1 / n << "," << window.giou / n << "," << window.track_queries / n << ","
        << std::setprecision(1) << std::fixed << seconds << "," << std::setprecision(4)
        << window.heatmap / n;
    rows_.push_back(row.str());
    curve_.emplace_back(step, mean);
    return mean;
  }
  /// Writes both files atomically beside `output`.
  void Write(const fs::path& output) const {
    std::string csv = "step,loss,classification,l1,giou,track_queries,seconds,heatmap\n";
    for (const std::string& r : rows_) csv += r + "\n";
    WriteFileAtomic(LossCsvPathFor(output), csv);
    WriteFileAtomic(LossPlotPathFor(output), PlotLoss(curve_));
  }
  double LastLoss() const { return curve_.empty() ? std::nan("") : curve_.back().second; }

 private:
  std::vector<std::string> rows_;
  std::vector<std::pair<int64_t, double>> curve_;
};

// --resume (returns the checkpoint's step, the log kept up to it) or --init-from (returns 0)
int64_t StartTraining(const TrainRunOptions& options, Trainer* trainer, LossLog* log) {
  if (options.resume) {
    const int64_t step = trainer->LoadCheckpoint(*options.resume);
    log->KeepUpTo(LossCsvPathFor(options.output), step);
    if (!options.quiet)
      std::cerr << "resumed from " << options.resume->string() << " at step " << step << "\n";
    return step;
  }
  if (options.init_from) {
    const auto [copied, total] = trainer->InitFrom(*options.init_from);
    if (!options.quiet)
      std::cerr << "warm start from " << options.init_from->string() << ": " << copied << " of "
                << total << " tensors copied (the rest differ in name or shape and start fresh)\n";
  }
  return 0;
}

void AddToWindow(const StepLoss& loss, StepLoss* window) {
  window->total += loss.total;
  window->classification += loss.classification;
  window->l1 += loss.l1;
  window->giou += loss.giou;
  window->heatmap += loss.heatmap;
  window->track_queries += loss.track_queries;
}

}  // namespace

TrainRunResult RunTraining(const TrainRunOptions& options) {
  TrainRunResult result;
  result.config = ResolveTrainingConfig(options, &result.settings_source);
  const LdTrackConfig& config = result.config;
  if (!options.quiet && !result.settings_source.empty()) {
    std::cerr << "inference settings kept from " << result.settings_source << ": "
              << InferenceSettingsSummary(config) << "\n";
  }
  SetComputeThreads(options.threads > 0 ? options.threads : ComputeThreadsFromEnv());
  const std::unique_ptr<PairSource> source = OpenTrainingData(options, config);
  Trainer trainer(config, ComputeDevice());
  LossLog log;
  int64_t step = StartTraining(options, &trainer, &log);
  const fs::path checkpoint = CheckpointPathFor(options.output);

  ProgressBar bar("train", config.train.steps);
  StepLoss window;
  int window_count = 0;
  double last_loss = log.LastLoss();
  const auto start = std::chrono::steady_clock::now();
  while (step < config.train.steps) {
    std::vector<TrainingPair> batch;
    for (int b = 0; b < config.train.batch; ++b) batch.push_back(source->Sample(trainer.Rng()));
    StepLoss loss;
    trainer.SetLearningRatesForStep(step + 1);
    try {
      loss = trainer.Step(batch);
    } catch (const TrainingDiverged& e) {
      bar.Finish("diverged");
      throw TrainingDiverged("step " + std::to_string(step + 1) + ": " + e.what() + " (" +
                             checkpoint.string() + ")");
    }
    ++step;
    AddToWindow(loss, &window);
    ++window_count;
    if (step % config.train.log_every == 0 || step == config.train.steps) {
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      last_loss = log.Add(step, window, window_count, seconds);
      log.Write(options.output);
      window = StepLoss{};
      window_count = 0;
    }
    bar.Update(step, "loss " + FormatFixed(loss.total, 3));
    if (step % config.train.checkpoint_every == 0 || step == config.train.steps) {
      trainer.SaveCheckpoint(checkpoint, step);
      SaveWeights(trainer.Net(), config, options.output);
    }
  }
  bar.Finish("loss " + FormatFixed(last_loss, 3));
  result.final_loss = last_loss;
  result.written =
      "wrote " + ConfigPathFor(options.output).string() + ": " + InferenceSettingsSummary(config) +
      " (" +
      (result.settings_source.empty() ? "profile '" + config.model.profile + "' defaults"
                                      : "kept from " + result.settings_source) +
      (options.inference_overrides.Any() || options.inference_boxes ? ", then the values given"
                                                                    : "") +
      ")";
  return result;
}

}  // namespace ldt::tracker::ldtrack
