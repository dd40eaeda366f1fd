#include "tracker/ldtrack/centre_heatmap.h"

#include <algorithm>
#include <cmath>

namespace ldt::tracker::ldtrack {

CentreHeatmapHeadImpl::CentreHeatmapHeadImpl(int dim) {
  conv1_ =
      register_module("conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(dim, 64, 3).padding(1)));
  conv2_ = register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(64, 1, 1)));
  torch::NoGradGuard no_grad;
  conv2_->bias.fill_(-2.19);  // sigmoid(-2.19) = 0.1
}

torch::Tensor CentreHeatmapHeadImpl::forward(const torch::Tensor& features) {
  return conv2_(torch::relu(conv1_(features)));
}

torch::Tensor FinestLevelMap(const Memory& memory) {
  const int64_t h = memory.shapes.front().height, w = memory.shapes.front().width;
  return memory.tokens.narrow(1, 0, h * w)
      .transpose(1, 2)
      .reshape({memory.tokens.size(0), memory.tokens.size(2), h, w});
}

int GaussianRadius(double height, double width, double min_overlap) {
  // CenterNet's gaussian_radius (the three cases: one corner inside, both inside, both outside)
  const double a1 = 1.0, b1 = height + width,
               c1 = width * height * (1 - min_overlap) / (1 + min_overlap);
  const double r1 = (b1 + std::sqrt(b1 * b1 - 4 * a1 * c1)) / 2;
  const double a2 = 4.0, b2 = 2 * (height + width), c2 = (1 - min_overlap) * width * height;
  const double r2 = (b2 + std::sqrt(b2 * b2 - 4 * a2 * c2)) / 2;
  const double a3 = 4 * min_overlap, b3 = -2 * min_overlap * (height + width);
  const double c3 = (min_overlap - 1) * width * height;
  const double r3 = (b3 + std::sqrt(b3 * b3 - 4 * a3 * c3)) / 2;
  return std::max(0, static_cast<int>(std::min({r1, r2, r3})));
}

torch::Tensor CentreHeatmapTarget(const torch::Tensor& boxes, int64_t height, int64_t width) {
  auto target = torch::zeros({height, width}, torch::kFloat);
  auto map = target.accessor<float, 2>();
  const auto b = boxes.to(torch::kCPU).to(torch::kFloat).contiguous();
  const auto v = b.accessor<float, 2>();
  for (int64_t i = 0; i < b.size(0); ++i) {
    const double w_cells = v[i][2] * width, h_cells = v[i][3] * height;
    if (!(w_cells > 0.0) || !(h_cells > 0.0)) continue;
    const int64_t cx = std::clamp<int64_t>(static_cast<int64_t>(v[i][0] * width), 0, width - 1);
    const int64_t cy = std::clamp<int64_t>(static_cast<int64_t>(v[i][1] * height), 0, height - 1);
    const int r = GaussianRadius(h_cells, w_cells);
    const double sigma = (2.0 * r + 1.0) / 6.0;
    for (int64_t y = std::max<int64_t>(0, cy - r); y <= std::min(height - 1, cy + r); ++y) {
      for (int64_t x = std::max<int64_t>(0, cx - r); x <= std::min(width - 1, cx + r); ++x) {
        const double d2 = static_cast<double>((x - cx) * (x - cx) + (y - cy) * (y - cy));
        const float g = static_cast<float>(std::exp(-d2 / (2.0 * sigma * sigma)));
        map[y][x] = std::max(map[y][x], g);
      }
    }
  }
  return target;
}

torch::Tensor CentreFocalLoss(const torch::Tensor& logits, const torch::Tensor& target) {
  const auto log_p = torch::nn::functional::logsigmoid(logits);
  const auto log_not_p = torch::nn::functional::logsigmoid(-logits);
  const auto p = torch::sigmoid(logits);
  const auto peak = target.ge(1.0).to(logits.dtype());
  const auto positive = -(peak * (1 - p).pow(2) * log_p).sum();
  const auto negative = -((1 - peak) * (1 - target).pow(4) * p.pow(2) * log_not_p).sum();
  return (positive + negative) / std::max(1.0, peak.sum().item<double>());
}

}  // namespace ldt::tracker::ldtrack
