#include "tracker/ldtrack/diffusion.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ldt::tracker::ldtrack {

CosineSchedule::CosineSchedule(int steps) {
  LDT_CHECK(steps >= 2, "steps " << steps);
  auto f = [steps](double t) {
    const double v = std::cos((t / steps + 0.008) / 1.008 * M_PI / 2.0);
    return v * v;
  };
  double product = 1.0;
  for (int s = 0; s < steps; ++s) {
    const double beta = std::min(1.0 - f(s + 1) / f(s), 0.999);
    product *= 1.0 - beta;
    alpha_bar_.push_back(product);
  }
}

torch::Tensor CosineSchedule::QSample(const torch::Tensor& x0, int s,
                                      const torch::Tensor& noise) const {
  const double a = AlphaBar(s);
  return std::sqrt(a) * x0 + std::sqrt(1.0 - a) * noise;
}

torch::Tensor CosineSchedule::DdimStep(const torch::Tensor& x_s, int s, int next,
                                       const torch::Tensor& x0) const {
  if (next < 0) return x0;
  const double a = AlphaBar(s), a_next = AlphaBar(next);
  auto eps = (x_s / std::sqrt(a) - x0) / std::sqrt(1.0 / a - 1.0);
  return std::sqrt(a_next) * x0 + std::sqrt(1.0 - a_next) * eps;
}

std::vector<std::pair<int, int>> CosineSchedule::SamplingPairs(int sampling_steps) const {
  std::vector<int> times;
  const int total = Steps();
  for (int i = sampling_steps; i >= 0; --i) {
    times.push_back(
        static_cast<int>(std::floor(-1.0 + (total) * static_cast<double>(i) / sampling_steps)));
  }
  // times[0] == total - 1, times.back() == -1
  std::vector<std::pair<int, int>> pairs;
  for (size_t i = 0; i + 1 < times.size(); ++i) pairs.emplace_back(times[i], times[i + 1]);
  return pairs;
}

torch::Tensor BoxesToSignal(const torch::Tensor& boxes, double scale) {
  return (boxes * 2.0 - 1.0) * scale;
}

torch::Tensor SignalToBoxes(const torch::Tensor& signal, double scale) {
  return ((signal.clamp(-scale, scale) / scale + 1.0) / 2.0).clamp(0.0, 1.0);
}

torch::Tensor SeededNormal(std::mt19937_64& rng, at::IntArrayRef shape) {
  auto t = torch::empty(shape, torch::kFloat);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  float* data = t.data_ptr<float>();
  for (int64_t i = 0; i < t.numel(); ++i) data[i] = normal(rng);
  return t;
}

torch::Tensor PadBoxes(const torch::Tensor& gt, int n, std::mt19937_64& rng) {
  auto boxes = gt.to(torch::kFloat).cpu();
  if (boxes.size(0) > n) {
    std::vector<int64_t> order(boxes.size(0));
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int64_t>(i);
    std::shuffle(order.begin(), order.end(), rng);
    order.resize(n);
    boxes = boxes.index_select(0, torch::tensor(order));
  }
  const int64_t pad = n - boxes.size(0);
  if (pad == 0) return boxes;
  auto extra = SeededNormal(rng, {pad, 4}) / 6.0 + 0.5;
  extra = extra.clamp(0.0, 1.0);
  auto xy = extra.narrow(1, 0, 2);
  auto wh = extra.narrow(1, 2, 2).clamp_min(1e-4);
  return torch::cat({boxes.view({-1, 4}), torch::cat({xy, wh}, 1)}, 0);
}

}  // namespace ldt::tracker::ldtrack
