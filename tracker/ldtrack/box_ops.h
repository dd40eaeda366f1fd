#pragma once
// Box tensor helpers. Normalised boxes are (cx, cy, w, h) in [0, 1] of the image; xyxy boxes are
// (x1, y1, x2, y2) in the same units.
#include <torch/torch.h>

#include <vector>

#include "tracker/core/box.h"

namespace ldt::tracker::ldtrack {

/// [..., 4] cxcywh -> [..., 4] xyxy.
torch::Tensor CxcywhToXyxy(const torch::Tensor& boxes);
/// [..., 4] xyxy -> [..., 4] cxcywh.
torch::Tensor XyxyToCxcywh(const torch::Tensor& boxes);
/// Pairwise generalised IoU of xyxy boxes: [N, 4] x [M, 4] -> [N, M] in [-1, 1].
torch::Tensor PairwiseGiou(const torch::Tensor& a, const torch::Tensor& b);
/// Element-wise generalised IoU of xyxy boxes: [N, 4], [N, 4] -> [N].
torch::Tensor ElementwiseGiou(const torch::Tensor& a, const torch::Tensor& b);
/// Pairwise IoU of xyxy boxes: [N, 4] x [M, 4] -> [N, M] in [0, 1].
torch::Tensor PairwiseIou(const torch::Tensor& a, const torch::Tensor& b);
/// Element-wise IoU of xyxy boxes: [N, 4], [N, 4] -> [N].
torch::Tensor ElementwiseIou(const torch::Tensor& a, const torch::Tensor& b);
/// logit(x) with x clamped to [eps, 1 - eps].
torch::Tensor InverseSigmoid(const torch::Tensor& x, double eps = 1e-5);

/// One normalised cxcywh box (a tensor of 4 values, any device and float type) -> the same box as
/// a Box in normalised units (left, top, width, height), unclipped; computed in double.
Box CxcywhToBox(const torch::Tensor& cxcywh);
/// One normalised cxcywh box (4 floats) -> a box in pixels of a width x height image, its corners
/// clipped to the image. Inference turns every decoder output into a track box this way.
Box NormalisedBoxToPixels(const float* cxcywh, int width, int height);
/// Reference boxes of track queries, [n, 4] normalised cxcywh (CPU, float), from track boxes in
/// pixels of a width x height image; each value is clamped to [1e-4, 1].
torch::Tensor TrackReferenceBoxes(const std::vector<Box>& boxes, int width, int height);
/// What a decoder output box [n, 4] (normalised cxcywh) becomes as the next frame's track query
/// reference box: NormalisedBoxToPixels, then TrackReferenceBoxes, in units of a width x height
/// image (so clipped to the image). Training uses this for its T-1 -> T track queries, inference
/// takes the same two steps with the track manager in between. Returns [n, 4] on boxes' device.
torch::Tensor ClipTrackReferenceBoxes(const torch::Tensor& cxcywh, int width, int height);

}  // namespace ldt::tracker::ldtrack
