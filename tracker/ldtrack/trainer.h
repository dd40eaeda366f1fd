#pragma once
// LDTrack's training subsystem (paper Sec. 3.2 and 5): frame pairs (T-1, T); at T-1 one reverse
// step from noised LFEN(GT) (eq. 9) without gradients, matched outputs become track queries
// (with TrackFormer's augmentation); at T the decoder takes [Z_T^S ; Z_{T-1}^{s0}] (eq. 10) and
// the set prediction loss (eq. 11-13) is minimised with AdamW and gradient clipping.
#include <torch/torch.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tracker/ldtrack/centre_heatmap.h"
#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/mot_data.h"
#include "tracker/ldtrack/network.h"
#include "tracker/ldtrack/set_loss.h"

namespace ldt::tracker::ldtrack {

/// A non-finite loss or gradient: training stops, the last good checkpoint stays on disk.
class TrainingDiverged : public std::runtime_error {
 public:
  explicit TrainingDiverged(const std::string& m) : std::runtime_error(m) {}
};

/// Mean loss of one optimiser step.
struct StepLoss {
  double total = 0.0, classification = 0.0, l1 = 0.0, giou = 0.0;
  double heatmap = 0.0;   // the centre-heatmap loss, unweighted (0 when train.heatmap_weight is 0)
  int track_queries = 0;  // track queries used at T (summed over the batch)
};

/// TrackFormer's false-track augmentation at T-1: one Bernoulli(false_prob) draw per true track
/// query (`true_tracks` of them); each success adds one query drawn uniformly from `unmatched` (the
/// queries not matched to a ground-truth box) without replacement, so no query is drawn twice and
/// the draws stop once `unmatched` is used up. Returns the drawn queries in the order drawn.
/// Deterministic for a generator state.
std::vector<int64_t> SampleFalseTracks(int true_tracks, std::vector<int64_t> unmatched,
                                       double false_prob, std::mt19937_64& rng);

/// Track reference jitter (train.track_box_jitter): each row of `cxcywh` [N, 4] (normalised)
/// gets its centre moved by N(0, jitter) times its width and height and its width and height
/// scaled by exp(N(0, jitter)), four draws per row in that order. Returns a new tensor; `jitter`
/// 0 returns the input unchanged and draws nothing.
torch::Tensor JitterTrackReferenceBoxes(const torch::Tensor& cxcywh, double jitter,
                                        std::mt19937_64& rng);

/// The track queries that training carries from T-1 to T.
struct TrainingTrackQueries {
  std::vector<int64_t>
      rows;              // rows of the T-1 decoder output: the true tracks, then the false ones
  std::vector<int> ids;  // ground-truth identity of each row, -1 for a false track
  torch::Tensor boxes;   // [rows, 4] reference boxes (normalised cxcywh): the T-1 output boxes,
                         // jittered (JitterTrackReferenceBoxes), then clipped to the image as
                         // at inference (ClipTrackReferenceBoxes)
};

class Trainer {
 public:
  /// Builds the network (parameters drawn after torch::manual_seed(config.train.seed)), the
  /// centre-heatmap head when train.heatmap_weight > 0 (drawn after the network, so the network's
  /// initial weights do not depend on it) and the optimiser: AdamW, lr_backbone for the ResNet, lr
  /// for everything else.
  Trainer(const LdTrackConfig& config, const torch::Device& device);

  /// One optimiser step over `pairs` (losses averaged). Throws TrainingDiverged on NaN / inf.
  StepLoss Step(const std::vector<TrainingPair>& pairs);

  /// Sets the learning rates for optimiser step `step` (1-based): lr_backbone and lr, times
  /// lr_drop_factor once step > lr_drop_step (when lr_drop_step > 0). Called before every step, so
  /// the configured rates also override those stored in a resumed checkpoint.
  void SetLearningRatesForStep(int64_t step);
  /// The current learning rates {backbone, transformer}.
  std::pair<double, double> LearningRates() const;

  /// Writes model, optimiser, step count, generator state, config and the heatmap head, if any
  /// (atomically).
  void SaveCheckpoint(const std::filesystem::path& path, int64_t step) const;
  /// Restores a checkpoint written by SaveCheckpoint; returns its step. InputError if the file
  /// cannot be read, was written for another profile or model config (model.inference_boxes, an
  /// inference setting, may differ), or with training options that differ from this trainer's
  /// other than ResumableTrainOptions() (the message names each: "train.NAME: OLD -> NEW").
  int64_t LoadCheckpoint(const std::filesystem::path& path);
  /// Warm start from a weights file of any config: copies every parameter and buffer whose name
  /// and shape match, leaves the rest as initialised. From a source with fewer feature levels
  /// (e.g. 2 -> 3, adding stride 8) its levels go to the coarsest slots of the level-shaped
  /// tensors (input projections, level embedding, deformable offsets and attention weights) and
  /// the new finest level starts fresh with a small attention share. From a source with fewer
  /// decoder layers, each added layer (with its class and box head) starts as a copy of the
  /// source's last one. Returns {copied, total}.
  std::pair<int, int> InitFrom(const std::filesystem::path& weights);

  /// Picks the track queries from the T-1 decoder output `boxes` [N_bx, 4] and its matching
  /// `match` to `targets` (MatchQueries): a matched query whose box has IoU >= track_min_iou with
  /// its ground truth is kept unless dropped (track_drop_prob), then SampleFalseTracks adds false
  /// tracks from all unmatched queries; their boxes are jittered (track_box_jitter) and clipped.
  /// Draws from the trainer's generator. (Public for tests.)
  TrainingTrackQueries SelectTrackQueries(const torch::Tensor& boxes, const std::vector<int>& match,
                                          const FrameTargets& targets);

  LdTrackNet& Net() { return net_; }
  std::mt19937_64& Rng() { return rng_; }
  const LdTrackConfig& Config() const { return config_; }

 private:
  // the loss of one pair; adds its track queries and unweighted heatmap loss to `stats`
  LossParts PairLoss(const TrainingPair& pair, StepLoss* stats);

  LdTrackConfig config_;
  torch::Device device_;
  LdTrackNet net_{nullptr};
  CentreHeatmapHead heatmap_{nullptr};  // training only (train.heatmap_weight > 0)
  std::unique_ptr<torch::optim::AdamW> optimizer_;
  std::mt19937_64 rng_;
};

}  // namespace ldt::tracker::ldtrack
