#pragma once
// One `ldtrack train` run around the Trainer (trainer.h): the training data, warm start or resume,
// the step loop with its loss log (CSV + PNG) and progress bar, checkpoints, the weights and the
// MODEL.json with resolved inference settings.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tracker/ldtrack/config.h"

namespace ldt::tracker::ldtrack {

/// Everything `ldtrack train` needs.
struct TrainRunOptions {
  std::vector<std::filesystem::path> data;  // sequence folders or folders of sequences
  bool synthetic = false;                   // train on SyntheticPairSource instead
  std::filesystem::path output;  // MODEL (.pt); MODEL.json, .ckpt, .loss.csv, .loss.png beside
  std::optional<std::filesystem::path> resume;
  std::optional<std::filesystem::path> init_from;  // warm start (ignored when resuming)
  LdTrackConfig config;
  // The inference and tracking settings written into MODEL.json (model.inference_boxes and the
  // tracking section; WithInferenceSettingsOf). With keep_inference_settings they are kept from
  // the first of: an existing MODEL.json; the JSON beside --init-from's weights; the JSON beside
  // --resume's checkpoint (CKPT with extension .json) - each only when it holds the same profile;
  // config's values otherwise. Without it, config's values are written. inference_overrides and
  // inference_boxes then replace single values.
  bool keep_inference_settings = true;
  TrackManagementOverrides inference_overrides;
  std::optional<int> inference_boxes;
  int threads = 0;  // 0 = all cores
  bool quiet = false;
};

/// What RunTraining did.
struct TrainRunResult {
  double final_loss = 0.0;      // the last logged loss
  LdTrackConfig config;         // the config written into MODEL.json
  std::string settings_source;  // the JSON the inference settings were kept from, empty: none
  /// "wrote MODEL.json: inference_boxes ..., sigma_cls ..., ... (kept from F | profile defaults)"
  std::string written;
};

/// The config RunTraining trains with and writes: options.config with the inference settings
/// resolved as TrainRunOptions describes. `source` (optional) receives the JSON they were kept
/// from (empty when none).
LdTrackConfig ResolveTrainingConfig(const TrainRunOptions& options, std::string* source = nullptr);

/// Paths written next to the model.
std::filesystem::path CheckpointPathFor(const std::filesystem::path& model);
std::filesystem::path LossCsvPathFor(const std::filesystem::path& model);
std::filesystem::path LossPlotPathFor(const std::filesystem::path& model);

/// Runs training to config.train.steps, logging every log_every steps (CSV + PNG, progress bar),
/// checkpointing every checkpoint_every steps and at the end, and writing the weights and
/// MODEL.json (ResolveTrainingConfig).
TrainRunResult RunTraining(const TrainRunOptions& options);

/// PNG bytes of a loss curve (x: step, y: loss).
std::vector<unsigned char> PlotLoss(const std::vector<std::pair<int64_t, double>>& points);

}  // namespace ldt::tracker::ldtrack
