#include "tracker/ldtrack/training_run.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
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
  const int w = 800, h = 450, left = 70, right = 20, top = 30, bottom = 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(img, cv::Point(left, top), cv::Point(w - right, h - bottom), cv::Scalar(0, 0, 0), 1);
  cv::putText(img, "LDTrack training loss", cv::Point(left, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "step", cv::Point(w / 2, h - 12), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!points.empty()) {
    double lo = points[0].second, hi = points[0].second;
    for (const auto& p : points) {
      lo = std::min(lo, p.second);
      hi = std::max(hi, p.second);
    }
    if (hi - lo < 1e-9) hi = lo + 1.0;
    const double x0 = static_cast<double>(points.front().first);
    const double x1 = std::max(x0 + 1.0, static_cast<double>(points.back().first));
    std::vector<cv::Point> line;
    for (const auto& p : points) {
      const int x = left + static_cast<int>((p.first - x0) / (x1 - x0) * (w - left - right));
      const int y = h - bottom - static_cast<int>((p.second - lo) / (hi - lo) * (h - top - bottom));
      line.emplace_back(x, y);
    }
    cv::polylines(img, line, false, cv::Scalar(200, 60, 20), 2, cv::LINE_AA);
    auto label = [&](double v, int y) {
      cv::putText(img, FormatFixed(v, 3), cv::Point(4, y), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    };
    label(hi, top + 10);
    label(lo, h - bottom);
    cv::putText(img, std::to_string(points.front().first), cv::Point(left, h - bottom + 18),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::putText(img, std::to_string(points.back().first), cv::Point(w - right - 60, h - bottom + 18),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  std::vector<unsigned char> png;
  cv::imencode(".png", img, png);
  return png;
}

LdTrackConfig ResolveTrainingConfig(const TrainRunOptions& options, std::string* source) {
  LdTrackConfig config = options.config;
  if (source != nullptr) source->clear();
  if (options.keep_inference_settings) {
    std::vector<fs::path> candidates{ConfigPathFor(options.output)};
    if (options.init_from && !options.resume) candidates.push_back(ConfigPathFor(*options.init_from));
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
std::unique_ptr<PairSource> OpenTrainingData(const TrainRunOptions& options, const LdTrackConfig& config) {
  if (options.synthetic) return std::make_unique<SyntheticPairSource>(config);
  if (options.data.empty()) throw InputError("ldtrack train: --data needs at least one folder");
  auto mot = std::make_unique<MotPairSource>(FindMotSequences(options.data), config);
  if (!options.quiet) std::cerr << "training data: " << mot->FrameCount() << " frames\n";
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
    if (!options.quiet) std::cerr << "resumed from " << options.resume->string() << " at step " << step << "\n";
    return step;
  }
  if (options.init_from) {
    const auto [copied, total] = trainer->InitFrom(*options.init_from);
    if (!options.quiet)
      std::cerr << "warm start from " << options.init_from->string() << ": " << copied << " of " << total
                << " tensors copied (the rest differ in name or shape and start fresh)\n";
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
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
  result.written = "wrote " + ConfigPathFor(options.output).string() + ": " +
                   InferenceSettingsSummary(config) + " (" +
                   (result.settings_source.empty()
                        ? "profile '" + config.model.profile + "' defaults"
                        : "kept from " + result.settings_source) +
                   (options.inference_overrides.Any() || options.inference_boxes
                        ? ", then the values given" : "") +
                   ")";
  return result;
}

}  // namespace ldt::tracker::ldtrack
