#include "tracker/ldtrack/deformable_attention.h"

#include <cmath>

#include "common/error.h"
#include "tracker/ldtrack/deformable_sampling_cpu.h"

namespace ldt::tracker::ldtrack {

namespace F = torch::nn::functional;

torch::Tensor DeformableAttentionCore(const torch::Tensor& value,
                                      const std::vector<LevelShape>& shapes,
                                      const torch::Tensor& locations,
                                      const torch::Tensor& weights) {
  const int64_t batch = value.size(0), heads = value.size(2), head_dim = value.size(3);
  const int64_t queries = locations.size(1), levels = locations.size(3), points = locations.size(4);
  LDT_CHECK(levels == static_cast<int64_t>(shapes.size()), "levels " << levels);
  // grid_sample wants [-1, 1] with -1 the left edge of the left pixel (align_corners = false)
  auto grids = 2.0 * locations - 1.0;
  std::vector<torch::Tensor> samples;
  int64_t start = 0;
  for (int64_t l = 0; l < levels; ++l) {
    const int64_t h = shapes[l].height, w = shapes[l].width;
    // [B, HW, M, Dh] -> [B * M, Dh, H, W]
    auto level_value = value.narrow(1, start, h * w)
                           .flatten(2)
                           .transpose(1, 2)
                           .reshape({batch * heads, head_dim, h, w});
    // [B, Lq, M, P, 2] -> [B * M, 1, Lq * P, 2]: one row of sample points per head, so that
    // grid_sample's CPU kernel vectorises over all Lq * P points (a [Lq, P] grid gives it rows of
    // only P points; the values are the same, each point is sampled independently)
    auto grid = grids.select(3, l).transpose(1, 2).reshape({batch * heads, 1, queries * points, 2});
    samples.push_back(F::grid_sample(level_value, grid,
                                     F::GridSampleFuncOptions()
                                         .mode(torch::kBilinear)
                                         .padding_mode(torch::kZeros)
                                         .align_corners(false))
                          .view({batch * heads, head_dim, queries, points}));  // [B * M, Dh, Lq, P]
    start += h * w;
  }
  LDT_CHECK(start == value.size(1), "value has " << value.size(1) << " tokens, shapes " << start);
  auto stacked = torch::stack(samples, -2).flatten(-2);  // [B * M, Dh, Lq, L * P]
  auto w = weights.transpose(1, 2).reshape({batch * heads, 1, queries, levels * points});
  return (stacked * w)
      .sum(-1)
      .view({batch, heads * head_dim, queries})
      .transpose(1, 2)
      .contiguous();
}

torch::Tensor TokenReferencePoints(const std::vector<LevelShape>& shapes) {
  std::vector<torch::Tensor> refs;
  for (const LevelShape& s : shapes) {
    auto ys = (torch::arange(s.height, torch::kFloat) + 0.5) / static_cast<double>(s.height);
    auto xs = (torch::arange(s.width, torch::kFloat) + 0.5) / static_cast<double>(s.width);
    auto grid = torch::meshgrid({ys, xs}, "ij");
    refs.push_back(torch::stack({grid[1].flatten(), grid[0].flatten()}, -1));
  }
  return torch::cat(refs, 0);
}

DeformableAttentionImpl::DeformableAttentionImpl(int dim, int levels, int heads, int points)
    : dim_(dim), levels_(levels), heads_(heads), points_(points) {
  sampling_offsets =
      register_module("sampling_offsets", torch::nn::Linear(dim, heads * levels * points * 2));
  attention_weights =
      register_module("attention_weights", torch::nn::Linear(dim, heads * levels * points));
  value_proj = register_module("value_proj", torch::nn::Linear(dim, dim));
  output_proj = register_module("output_proj", torch::nn::Linear(dim, dim));
  // Deformable DETR's initialisation: offsets start on rays in `heads` directions, point p at
  // distance p + 1; equal attention weights
  torch::NoGradGuard no_grad;
  sampling_offsets->weight.zero_();
  auto thetas = torch::arange(heads, torch::kFloat) * (2.0 * M_PI / heads);
  auto grid = torch::stack({thetas.cos(), thetas.sin()}, -1);
  grid = grid / std::get<0>(grid.abs().max(-1, true));
  grid = grid.view({heads, 1, 1, 2}).repeat({1, levels, points, 1});
  for (int p = 0; p < points; ++p) grid.select(2, p).mul_(p + 1);
  sampling_offsets->bias.copy_(grid.flatten());
  attention_weights->weight.zero_();
  attention_weights->bias.zero_();
  torch::nn::init::xavier_uniform_(value_proj->weight);
  value_proj->bias.zero_();
  torch::nn::init::xavier_uniform_(output_proj->weight);
  output_proj->bias.zero_();
}

torch::Tensor DeformableAttentionImpl::forward(const torch::Tensor& query,
                                               const torch::Tensor& reference,
                                               const torch::Tensor& input,
                                               const std::vector<LevelShape>& shapes) {
  const int64_t batch = query.size(0), queries = query.size(1), tokens = input.size(1);
  auto value = value_proj(input).view({batch, tokens, heads_, dim_ / heads_});
  auto offsets = sampling_offsets(query).view({batch, queries, heads_, levels_, points_, 2});
  auto weights =
      torch::softmax(attention_weights(query).view({batch, queries, heads_, levels_ * points_}), -1)
          .view({batch, queries, heads_, levels_, points_});
  // inference on the CPU takes the fused loop (the same sum, the locations never stored, a
  // fraction of the time); training keeps the differentiable grid_sample path
  if (!torch::GradMode::is_enabled() && value.device().is_cpu() &&
      value.scalar_type() == torch::kFloat && reference.scalar_type() == torch::kFloat) {
    return output_proj(DeformableAttentionSampleCpu(value, shapes, reference, offsets, weights));
  }
  torch::Tensor locations;
  if (reference.size(-1) == 2) {
    std::vector<float> norm;
    for (const LevelShape& s : shapes) {
      norm.push_back(static_cast<float>(s.width));
      norm.push_back(static_cast<float>(s.height));
    }
    auto normalizer = torch::tensor(norm).to(query.device()).view({1, 1, 1, levels_, 1, 2});
    locations = reference.reshape({batch, queries, 1, 1, 1, 2}) + offsets / normalizer;
  } else {
    LDT_CHECK(reference.size(-1) == 4, "reference last dim " << reference.size(-1));
    auto center = reference.narrow(-1, 0, 2).reshape({batch, queries, 1, 1, 1, 2});
    auto size = reference.narrow(-1, 2, 2).reshape({batch, queries, 1, 1, 1, 2});
    locations = center + offsets / static_cast<double>(points_) * size * 0.5;
  }
  return output_proj(DeformableAttentionCore(value, shapes, locations, weights));
}

}  // namespace ldt::tracker::ldtrack
