#pragma once
// SFEN (paper eq. 1): H_T = f_ENC(f_CNN(x_T)). ResNet-18 feature maps are flattened into H x W
// tokens, projected to D by a 1x1 convolution, given a sine positional encoding (plus a learned
// level embedding) and refined by a deformable-attention transformer encoder.
#include <torch/torch.h>

#include <mutex>
#include <utility>
#include <vector>

#include "tracker/ldtrack/backbone.h"
#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/deformable_attention.h"

namespace ldt::tracker::ldtrack {

/// DETR's normalised 2-D sine encoding of an H x W map: [H * W, dim] (dim / 2 for y, then x).
torch::Tensor SinePositionalEncoding(int64_t height, int64_t width, int dim);

/// Person feature embeddings of one image batch.
struct Memory {
  torch::Tensor tokens;            // [B, S, D] H_T
  std::vector<LevelShape> shapes;  // per level token grid, finest first
};

/// One encoder layer: deformable self-attention over all tokens, then an FFN (post-norm).
class EncoderLayerImpl : public torch::nn::Module {
 public:
  EncoderLayerImpl(const ModelConfig& config);
  /// tokens, pos [B, S, D]; reference [B, S, 2]. `fixed` [B, F, D] are tokens of the finest
  /// levels that are read but not updated (ModelConfig::encoded_levels; F = 0: none): the values
  /// are [fixed ; tokens], laid out as `shapes`. Returns the updated tokens [B, S, D].
  torch::Tensor forward(const torch::Tensor& tokens, const torch::Tensor& pos,
                        const torch::Tensor& reference, const std::vector<LevelShape>& shapes,
                        const torch::Tensor& fixed = {});

 private:
  DeformableAttention attention_{nullptr};
  torch::nn::LayerNorm norm1_{nullptr}, norm2_{nullptr};
  torch::nn::Linear ffn1_{nullptr}, ffn2_{nullptr};
};
TORCH_MODULE(EncoderLayer);

/// The self-attention feature extraction network.
class SfenImpl : public torch::nn::Module {
 public:
  explicit SfenImpl(const ModelConfig& config);
  /// image [B, 3, H, W] normalised -> H_T.
  Memory forward(const torch::Tensor& image);

  ResNet18 backbone{nullptr};

 private:
  /// The constant parts of a frame's encoding for these level shapes: each level's sine encoding
  /// [H_l * W_l, D] and every token's reference point [S, 2], computed on the first frame of
  /// each shape (~5 ms a frame otherwise) and reused; safe to call from several threads.
  std::pair<std::vector<torch::Tensor>, torch::Tensor> ShapeConstants(
      const std::vector<LevelShape>& shapes);

  std::vector<torch::nn::Sequential> input_proj_;
  torch::Tensor level_embed_;  // [L, D]
  torch::nn::ModuleList layers_{nullptr};
  int dim_;
  int encoded_levels_;  // 0 = all
  std::mutex constants_mutex_;
  std::vector<LevelShape> constants_shapes_;  // the shapes the cached constants belong to
  std::vector<torch::Tensor> sine_;           // per level [H_l * W_l, D]
  torch::Tensor token_reference_;             // [S, 2]
};
TORCH_MODULE(Sfen);

}  // namespace ldt::tracker::ldtrack
