#include "tracker/ldtrack/itrn.h"

#include <cmath>

#include "tracker/ldtrack/box_ops.h"
#include "tracker/ldtrack/lfen.h"

namespace ldt::tracker::ldtrack {

torch::Tensor TimestepEmbedding(const torch::Tensor& t, int dim) {
  const int half = dim / 2;
  auto freq = torch::exp(torch::arange(half, t.options().dtype(torch::kFloat)) *
                         (-std::log(10000.0) / (half - 1)));
  auto arg = t.to(torch::kFloat).unsqueeze(-1) * freq;
  return torch::cat({arg.sin(), arg.cos()}, -1);
}

DecoderLayerImpl::DecoderLayerImpl(const ModelConfig& c) {
  const int d = c.hidden_dim;
  self_attention_ = register_module(
      "self_attention",
      torch::nn::MultiheadAttention(torch::nn::MultiheadAttentionOptions(d, c.num_heads)));
  cross_attention_ = register_module(
      "cross_attention", DeformableAttention(d, c.feature_levels, c.num_heads, c.num_points));
  norm1_ = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  norm2_ = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  norm3_ = register_module("norm3", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  ffn1_ = register_module("ffn1", torch::nn::Linear(d, c.ffn_dim));
  ffn2_ = register_module("ffn2", torch::nn::Linear(c.ffn_dim, d));
  time_scale_shift_ = register_module("time_scale_shift", torch::nn::Linear(4 * d, 2 * d));
}

torch::Tensor DecoderLayerImpl::forward(const torch::Tensor& queries,
                                        const torch::Tensor& query_pos,
                                        const torch::Tensor& reference, const Memory& memory,
                                        const torch::Tensor& time) {
  // self-attention among box and track queries (MultiheadAttention wants [N, B, D])
  auto qk = (queries + query_pos).transpose(0, 1);
  auto attended = std::get<0>(
      self_attention_->forward(qk, qk, queries.transpose(0, 1), torch::Tensor(), false));
  auto x = norm1_(queries + attended.transpose(0, 1));
  // deformable cross-attention to H_T around each reference box
  x = norm2_(x + cross_attention_(x + query_pos, reference, memory.tokens, memory.shapes));
  // feed-forward network
  x = norm3_(x + ffn2_(torch::relu(ffn1_(x))));
  // time-step conditioning: x * (1 + scale) + shift
  auto scale_shift = time_scale_shift_(torch::silu(time)).unsqueeze(1).chunk(2, -1);
  return x * (scale_shift[0] + 1.0) + scale_shift[1];
}

ItrnImpl::ItrnImpl(const ModelConfig& c) : dim_(c.hidden_dim) {
  const int d = c.hidden_dim;
  layers_ = register_module("layers", torch::nn::ModuleList());
  class_heads_ = register_module("class_heads", torch::nn::ModuleList());
  box_heads_ = register_module("box_heads", torch::nn::ModuleList());
  const double prior_bias = -std::log((1.0 - 0.01) / 0.01);  // focal-loss prior p = 0.01
  for (int i = 0; i < c.decoder_layers; ++i) {
    layers_->push_back(DecoderLayer(c));
    torch::nn::Linear class_head(d, 1);
    {
      torch::NoGradGuard no_grad;
      class_head->bias.fill_(prior_bias);
    }
    class_heads_->push_back(class_head);
    torch::nn::Sequential box_head(torch::nn::Linear(d, d), torch::nn::ReLU(),
                                   torch::nn::Linear(d, d), torch::nn::ReLU(),
                                   torch::nn::Linear(d, 4));
    {
      torch::NoGradGuard no_grad;
      auto last = box_head->ptr(4)->as<torch::nn::LinearImpl>();
      last->weight.zero_();
      last->bias.zero_();
    }
    box_heads_->push_back(box_head);
  }
  time_mlp_ = register_module("time_mlp",
                              torch::nn::Sequential(torch::nn::Linear(d, 4 * d), torch::nn::GELU(),
                                                    torch::nn::Linear(4 * d, 4 * d)));
  query_pos_mlp_ = register_module(
      "query_pos_mlp",
      torch::nn::Sequential(torch::nn::Linear(d, d), torch::nn::ReLU(), torch::nn::Linear(d, d)));
}

DecoderOutput ItrnImpl::forward(const torch::Tensor& queries, const torch::Tensor& reference,
                                const Memory& memory, const torch::Tensor& t) {
  DecoderOutput out;
  auto time = time_mlp_->forward(TimestepEmbedding(t, dim_));
  auto x = queries;
  auto ref = reference;
  for (size_t l = 0; l < layers_->size(); ++l) {
    auto pos = query_pos_mlp_->forward(BoxSineEmbedding(ref, dim_));
    x = layers_->ptr(l)->as<DecoderLayerImpl>()->forward(x, pos, ref, memory, time);
    auto delta = box_heads_->ptr(l)->as<torch::nn::SequentialImpl>()->forward(x);
    auto boxes = torch::sigmoid(InverseSigmoid(ref) + delta);
    out.logits.push_back(class_heads_->ptr(l)->as<torch::nn::LinearImpl>()->forward(x).squeeze(-1));
    out.boxes.push_back(boxes);
    ref = boxes.detach();
  }
  out.embeddings = x;
  return out;
}

}  // namespace ldt::tracker::ldtrack
