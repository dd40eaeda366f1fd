#pragma once
// The LDTrack network: SFEN, ITRN and LFEN with the LBD schedule, plus one inference pass per
// frame (DDIM over the configured sampling steps). Boxes are normalised cxcywh in [0, 1].
#include <torch/torch.h>

#include <opencv2/core.hpp>
#include <random>

#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/diffusion.h"
#include "tracker/ldtrack/itrn.h"
#include "tracker/ldtrack/lfen.h"
#include "tracker/ldtrack/sfen.h"

namespace ldt::tracker::ldtrack {

/// Track queries Z_{T-1}^{s0} fed to the decoder beside the box queries.
struct TrackQueries {
  torch::Tensor embeddings;  // [B, N_tk, D] (N_tk may be 0)
  torch::Tensor boxes;       // [B, N_tk, 4] reference boxes (the tracks' last boxes)
};

/// Result of one frame: the last decoder layer's outputs for the N_bx box queries and the N_tk
/// track queries.
struct FramePrediction {
  torch::Tensor box_scores;        // [N_bx] p(person)
  torch::Tensor boxes;             // [N_bx, 4]
  torch::Tensor box_embeddings;    // [N_bx, D]
  torch::Tensor track_scores;      // [N_tk]
  torch::Tensor track_boxes;       // [N_tk, 4]
  torch::Tensor track_embeddings;  // [N_tk, D]
};

class LdTrackNetImpl : public torch::nn::Module {
 public:
  explicit LdTrackNetImpl(const ModelConfig& config);

  /// BGR 8-bit image of any size -> [1, 3, H, W] float, resized to the profile's input size,
  /// scaled to [0, 1] and ImageNet-normalised, on `device`.
  torch::Tensor Preprocess(const cv::Mat& bgr, const torch::Device& device) const;
  /// SFEN: image [B, 3, H, W] -> H_T.
  Memory Encode(const torch::Tensor& image);
  /// One ITRN pass (eq. 2): box queries LFEN(noised_boxes) [B, N_bx, 4] concatenated with the
  /// track queries; t [B] diffusion step of the box queries.
  DecoderOutput Decode(const Memory& memory, const torch::Tensor& noised_boxes,
                       const TrackQueries& tracks, const torch::Tensor& t);
  /// Inference for one frame (no gradients): x_S ~ N(0, I) from `rng`, DDIM steps S -> 0; the
  /// track queries take part in every step and their last outputs are returned.
  FramePrediction Infer(const torch::Tensor& image, const TrackQueries& tracks,
                        std::mt19937_64& rng);
  /// The same from an already encoded frame (Encode(image)): what a tuning run reuses when only
  /// the track-management thresholds change. Draws from `rng` exactly as Infer does.
  FramePrediction InferFromMemory(const Memory& memory, const TrackQueries& tracks,
                                  std::mt19937_64& rng);
  /// Empty track queries on `device`.
  TrackQueries NoTracks(const torch::Device& device) const;

  const ModelConfig& Config() const { return config_; }
  const CosineSchedule& Schedule() const { return schedule_; }

  Sfen sfen{nullptr};
  Itrn itrn{nullptr};
  Lfen lfen{nullptr};

 private:
  ModelConfig config_;
  CosineSchedule schedule_;
};
TORCH_MODULE(LdTrackNet);

}  // namespace ldt::tracker::ldtrack
