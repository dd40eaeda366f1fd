#pragma once
// Dense auxiliary supervision for LDTrack's training (not in the paper; train.heatmap_weight): a
// CenterNet-style person-centre heatmap (Zhou et al. 2019, "Objects as Points") predicted from the
// finest feature level of SFEN's memory (stride 8 in the `small` profile), trained with
// CenterNet's penalty-reduced focal loss against Gaussian peaks at the ground-truth box centres.
// It shapes the fine features the decoder samples, so that every person, small or partly hidden,
// leaves a mark in them. Training only: the head is not part of the saved weights and inference
// never runs it.
#include <torch/torch.h>

#include "tracker/ldtrack/sfen.h"

namespace ldt::tracker::ldtrack {

/// The heatmap head: 3x3 conv (D -> 64), ReLU, 1x1 conv (64 -> 1), output bias -2.19 so that
/// every cell starts at p = 0.1 (CenterNet's prior).
class CentreHeatmapHeadImpl : public torch::nn::Module {
 public:
  explicit CentreHeatmapHeadImpl(int dim);
  /// features [B, D, H, W] -> logits [B, 1, H, W].
  torch::Tensor forward(const torch::Tensor& features);

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
};
TORCH_MODULE(CentreHeatmapHead);

/// The finest level of `memory` as a map: tokens [B, S, D] -> [B, D, H, W] with H x W =
/// memory.shapes.front() (the finest level's tokens come first in memory.tokens).
torch::Tensor FinestLevelMap(const Memory& memory);

/// CenterNet's Gaussian radius (cells) for a box of `height` x `width` cells such that a box
/// whose corners are shifted within the radius keeps IoU >= min_overlap; the smallest root of
/// the three corner cases, floored and never below 0.
int GaussianRadius(double height, double width, double min_overlap = 0.7);

/// Target heatmap [H, W] (float, CPU) for normalised cxcywh `boxes` [N, 4]: each box puts a
/// Gaussian (sigma = (2r + 1) / 6, r = GaussianRadius of its size in cells) with peak exactly 1
/// at the cell holding its centre; overlapping Gaussians take the element-wise maximum.
torch::Tensor CentreHeatmapTarget(const torch::Tensor& boxes, int64_t height, int64_t width);

/// CenterNet's penalty-reduced focal loss (alpha 2, beta 4) of `logits` [H, W] against `target`
/// [H, W] (same device): sum over peaks of -(1 - p)^2 log p, plus over other cells of
/// -(1 - y)^4 p^2 log(1 - p), divided by max(1, number of peaks). A scalar.
torch::Tensor CentreFocalLoss(const torch::Tensor& logits, const torch::Tensor& target);

}  // namespace ldt::tracker::ldtrack
