#include "tracker/ldtrack/sfen.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ldt::tracker::ldtrack {

torch::Tensor SinePositionalEncoding(int64_t height, int64_t width, int dim) {
  const int half = dim / 2;
  const double scale = 2.0 * M_PI, eps = 1e-6;
  auto y = (torch::arange(1, height + 1, torch::kFloat) / (height + eps) * scale).view({height, 1});
  auto x = (torch::arange(1, width + 1, torch::kFloat) / (width + eps) * scale).view({1, width});
  auto k = torch::arange(half, torch::kFloat);
  auto dim_t = torch::pow(10000.0, 2.0 * torch::floor(k / 2) / half);  // [half]
  auto encode = [&](const torch::Tensor& v) {
    auto p = v.unsqueeze(-1) / dim_t;  // [..., half]
    auto even = p.index({"...", torch::indexing::Slice(0, torch::indexing::None, 2)}).sin();
    auto odd = p.index({"...", torch::indexing::Slice(1, torch::indexing::None, 2)}).cos();
    return torch::stack({even, odd}, -1).flatten(-2);
  };
  auto pos_y = encode(y.expand({height, width}));
  auto pos_x = encode(x.expand({height, width}));
  return torch::cat({pos_y, pos_x}, -1).view({height * width, 2 * half});
}

EncoderLayerImpl::EncoderLayerImpl(const ModelConfig& c) {
  attention_ = register_module(
      "attention", DeformableAttention(c.hidden_dim, c.feature_levels, c.num_heads, c.num_points));
  norm1_ =
      register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.hidden_dim})));
  norm2_ =
      register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.hidden_dim})));
  ffn1_ = register_module("ffn1", torch::nn::Linear(c.hidden_dim, c.ffn_dim));
  ffn2_ = register_module("ffn2", torch::nn::Linear(c.ffn_dim, c.hidden_dim));
}

torch::Tensor EncoderLayerImpl::forward(const torch::Tensor& tokens, const torch::Tensor& pos,
                                        const torch::Tensor& reference,
                                        const std::vector<LevelShape>& shapes,
                                        const torch::Tensor& fixed) {
  const torch::Tensor values =
      fixed.defined() && fixed.size(1) > 0 ? torch::cat({fixed, tokens}, 1) : tokens;
  auto x = norm1_(tokens + attention_(tokens + pos, reference, values, shapes));
  return norm2_(x + ffn2_(torch::relu(ffn1_(x))));
}

SfenImpl::SfenImpl(const ModelConfig& c) : dim_(c.hidden_dim), encoded_levels_(c.encoded_levels) {
  backbone = register_module("backbone", ResNet18(c.backbone_widths, c.feature_levels));
  const std::vector<int> channels = backbone->OutputChannels();
  const int groups = c.hidden_dim % 32 == 0 ? 32 : 4;
  for (size_t l = 0; l < channels.size(); ++l) {
    torch::nn::Sequential proj(
        torch::nn::Conv2d(torch::nn::Conv2dOptions(channels[l], c.hidden_dim, 1)),
        torch::nn::GroupNorm(torch::nn::GroupNormOptions(groups, c.hidden_dim)));
    input_proj_.push_back(register_module("input_proj" + std::to_string(l), proj));
  }
  level_embed_ =
      register_parameter("level_embed", torch::randn({c.feature_levels, c.hidden_dim}) * 0.02);
  layers_ = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.encoder_layers; ++i) layers_->push_back(EncoderLayer(c));
}

std::pair<std::vector<torch::Tensor>, torch::Tensor> SfenImpl::ShapeConstants(
    const std::vector<LevelShape>& shapes) {
  std::lock_guard<std::mutex> lock(constants_mutex_);
  const auto same = [](const LevelShape& a, const LevelShape& b) {
    return a.height == b.height && a.width == b.width;
  };
  if (!token_reference_.defined() ||
      !std::equal(shapes.begin(), shapes.end(), constants_shapes_.begin(), constants_shapes_.end(),
                  same)) {
    torch::NoGradGuard no_grad;
    sine_.clear();
    for (const LevelShape& s : shapes) {
      sine_.push_back(SinePositionalEncoding(s.height, s.width, dim_));
    }
    token_reference_ = TokenReferencePoints(shapes);
    constants_shapes_ = shapes;
  }
  return {sine_, token_reference_};
}

Memory SfenImpl::forward(const torch::Tensor& image) {
  const std::vector<torch::Tensor> maps = backbone(image);
  Memory memory;
  std::vector<torch::Tensor> tokens, positions;
  for (size_t l = 0; l < maps.size(); ++l) {
    auto projected = input_proj_[l]->forward(maps[l]);  // [B, D, H, W]
    memory.shapes.push_back({projected.size(2), projected.size(3)});
    tokens.push_back(projected.flatten(2).transpose(1, 2));
  }
  // the finest levels beyond encoded_levels are values only: [fixed ; encoded]
  const size_t fixed_levels =
      encoded_levels_ > 0 ? maps.size() - static_cast<size_t>(encoded_levels_) : 0;
  const auto split = [&](const std::vector<torch::Tensor>& parts, bool encoded) {
    std::vector<torch::Tensor> chosen(encoded ? parts.begin() + fixed_levels : parts.begin(),
                                      encoded ? parts.end() : parts.begin() + fixed_levels);
    return chosen.empty() ? torch::Tensor() : torch::cat(chosen, 1);
  };
  auto x = split(tokens, true);
  const torch::Tensor fixed = split(tokens, false);
  // positions only for the encoded levels (the queries); the fixed ones are values only
  const auto [sine, token_reference] = ShapeConstants(memory.shapes);
  for (size_t l = fixed_levels; l < maps.size(); ++l) {
    positions.push_back(
        (sine[l].to(image.device()) + level_embed_[static_cast<int64_t>(l)]).unsqueeze(0));
  }
  auto pos = torch::cat(positions, 1);
  auto reference = token_reference.to(image.device());
  if (fixed.defined()) reference = reference.narrow(0, fixed.size(1), x.size(1));
  reference = reference.unsqueeze(0).expand({x.size(0), x.size(1), 2});
  for (const auto& layer : *layers_) {
    x = layer->as<EncoderLayerImpl>()->forward(x, pos, reference, memory.shapes, fixed);
  }
  // the decoder samples every level by location: the fine ones as projected, the rest encoded
  memory.tokens = fixed.defined() ? torch::cat({fixed, x}, 1) : x;
  return memory;
}

}  // namespace ldt::tracker::ldtrack
