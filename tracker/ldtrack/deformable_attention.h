#pragma once
// Multi-scale deformable attention (Zhu et al. 2021, Deformable DETR) in plain LibTorch: each query
// samples n_points locations per head and level around its reference point with bilinear
// grid_sample and sums them with softmax weights. Without gradients on the CPU the module takes
// the fused loop of deformable_sampling_cpu.h instead (the same sum, a fraction of the time).
#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace ldt::tracker::ldtrack {

/// Size of one feature level, in tokens.
struct LevelShape {
  int64_t height = 0;
  int64_t width = 0;
};

/// The sampling core. value [B, S, M, Dh] (S = sum of H_l * W_l, levels concatenated row-major);
/// locations [B, Lq, M, L, P, 2] as (x, y) in [0, 1] of each level (0 = left/top edge of the map);
/// weights [B, Lq, M, L, P]. Returns [B, Lq, M * Dh]: sum over levels and points of weight times
/// the bilinearly interpolated value (zero outside the map).
torch::Tensor DeformableAttentionCore(const torch::Tensor& value,
                                      const std::vector<LevelShape>& shapes,
                                      const torch::Tensor& locations, const torch::Tensor& weights);

/// Reference points of every token of every level: [S, 2] (x, y) pixel centres in [0, 1].
torch::Tensor TokenReferencePoints(const std::vector<LevelShape>& shapes);

/// The learned module: value / output projections, sampling offsets and attention weights.
class DeformableAttentionImpl : public torch::nn::Module {
 public:
  DeformableAttentionImpl(int dim, int levels, int heads, int points);
  /// query [B, Lq, D]; reference [B, Lq, 2] points (x, y) or [B, Lq, 4] boxes (cx, cy, w, h), both
  /// normalised; input [B, S, D] flattened levels. Offsets are in tokens of each level for point
  /// references and in fractions of half the box size for box references. Returns [B, Lq, D].
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& reference,
                        const torch::Tensor& input, const std::vector<LevelShape>& shapes);

  torch::nn::Linear sampling_offsets{nullptr}, attention_weights{nullptr}, value_proj{nullptr},
      output_proj{nullptr};

 private:
  int dim_, levels_, heads_, points_;
};
TORCH_MODULE(DeformableAttention);

}  // namespace ldt::tracker::ldtrack
