#pragma once
// ITRN (paper eq. 2-3): a transformer decoder over the queries [Z_T^s ; Z_{T-1}^{s0}] (N_bx noised
// box embeddings followed by N_tk track embeddings). Each layer: self-attention among all
// queries, deformable cross-attention to H_T sampled around each query's reference box (Deformable
// DETR with box refinement; chosen over dense cross-attention because it ties every query to
// its own box, costs O(N * heads * points) instead of O(N * H * W), and is the encoder's
// mechanism), an FFN, and a scale/shift by the diffusion time-step embedding (DiffusionDet).
// Per-layer heads predict a person logit and a box refinement of the reference box:
// b = sigmoid(logit(b_ref) + delta); the refined (detached) box is the next layer's reference.
#include <torch/torch.h>

#include <vector>

#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/deformable_attention.h"
#include "tracker/ldtrack/sfen.h"

namespace ldt::tracker::ldtrack {

/// Sinusoidal embedding of diffusion steps: t [B] -> [B, dim].
torch::Tensor TimestepEmbedding(const torch::Tensor& t, int dim);

/// Outputs of every decoder layer (the last is the prediction; the others feed auxiliary losses).
struct DecoderOutput {
  std::vector<torch::Tensor> logits;  // per layer [B, N] person logits
  std::vector<torch::Tensor> boxes;   // per layer [B, N, 4] normalised cxcywh
  torch::Tensor embeddings;           // [B, N, D] Z^{s0}: the final query states
};

/// One decoder layer.
class DecoderLayerImpl : public torch::nn::Module {
 public:
  explicit DecoderLayerImpl(const ModelConfig& config);
  /// queries, query_pos [B, N, D]; reference [B, N, 4]; time [B, 4D]. Returns [B, N, D].
  torch::Tensor forward(const torch::Tensor& queries, const torch::Tensor& query_pos,
                        const torch::Tensor& reference, const Memory& memory,
                        const torch::Tensor& time);

 private:
  torch::nn::MultiheadAttention self_attention_{nullptr};
  DeformableAttention cross_attention_{nullptr};
  torch::nn::LayerNorm norm1_{nullptr}, norm2_{nullptr}, norm3_{nullptr};
  torch::nn::Linear ffn1_{nullptr}, ffn2_{nullptr}, time_scale_shift_{nullptr};
};
TORCH_MODULE(DecoderLayer);

/// The iterative track refinement network (decoder, time MLP, class and box heads).
class ItrnImpl : public torch::nn::Module {
 public:
  explicit ItrnImpl(const ModelConfig& config);
  /// queries [B, N, D] (box latents then track embeddings); reference [B, N, 4] boxes; t [B]
  /// diffusion step of the box queries.
  DecoderOutput forward(const torch::Tensor& queries, const torch::Tensor& reference,
                        const Memory& memory, const torch::Tensor& t);

 private:
  torch::nn::ModuleList layers_{nullptr};
  torch::nn::ModuleList class_heads_{nullptr};
  torch::nn::ModuleList box_heads_{nullptr};
  torch::nn::Sequential time_mlp_{nullptr};
  torch::nn::Sequential query_pos_mlp_{nullptr};
  int dim_;
};
TORCH_MODULE(Itrn);

}  // namespace ldt::tracker::ldtrack
