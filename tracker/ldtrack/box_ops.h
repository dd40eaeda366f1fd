#pragma once
// Box tensor helpers. Normalised boxes are (cx, cy, w, h) in [0, 1] of the image; xyxy boxes are
// (x1, y1, x2, y2) in the same units.
#include <torch/torch.h>

namespace ldt::tracker::ldtrack {

/// [..., 4] cxcywh -> [..., 4] xyxy.
torch::Tensor CxcywhToXyxy(const torch::Tensor& boxes);
/// [..., 4] xyxy -> [..., 4] cxcywh.
torch::Tensor XyxyToCxcywh(const torch::Tensor& boxes);
/// Pairwise generalised IoU of xyxy boxes: [N, 4] x [M, 4] -> [N, M] in [-1, 1].
torch::Tensor PairwiseGiou(const torch::Tensor& a, const torch::Tensor& b);
/// Element-wise generalised IoU of xyxy boxes: [N, 4], [N, 4] -> [N].
torch::Tensor ElementwiseGiou(const torch::Tensor& a, const torch::Tensor& b);
/// logit(x) with x clamped to [eps, 1 - eps].
torch::Tensor InverseSigmoid(const torch::Tensor& x, double eps = 1e-5);

}  // namespace ldt::tracker::ldtrack
