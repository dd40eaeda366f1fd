#pragma once
// Multi-scale deformable attention's sampling core as one fused CPU loop, for inference: the same
// sum as DeformableAttentionCore (bilinear, zeros outside the map, align_corners = false) without
// grid_sample's per-level buffers, the stack and the weighted reduction. No autograd.
#include <torch/torch.h>

#include <vector>

#include "tracker/ldtrack/deformable_attention.h"

namespace ldt::tracker::ldtrack {

/// DeformableAttentionCore's contract (value [B, S, M, Dh], locations [B, Lq, M, L, P, 2] as
/// (x, y) in [0, 1], weights [B, Lq, M, L, P]; returns [B, Lq, M * Dh]) for float CPU tensors,
/// computed in one pass per query and head; parallel over queries with LibTorch's threads.
/// Non-finite or far-outside locations contribute zero. Gradients do not flow through it.
torch::Tensor DeformableAttentionCoreCpu(const torch::Tensor& value,
                                         const std::vector<LevelShape>& shapes,
                                         const torch::Tensor& locations,
                                         const torch::Tensor& weights);

/// DeformableAttentionImpl's sampling from its parts, for float CPU tensors: reference
/// [B, Lq, 2] points (offsets in tokens of each level) or [B, Lq, 4] boxes (cx, cy, w, h; offsets
/// in fractions of half the box size over P), offsets [B, Lq, M, L, P, 2], weights
/// [B, Lq, M, L, P]. The locations are computed inside the loop, never stored. Returns
/// [B, Lq, M * Dh]. No autograd.
torch::Tensor DeformableAttentionSampleCpu(const torch::Tensor& value,
                                           const std::vector<LevelShape>& shapes,
                                           const torch::Tensor& reference,
                                           const torch::Tensor& offsets,
                                           const torch::Tensor& weights);

}  // namespace ldt::tracker::ldtrack
