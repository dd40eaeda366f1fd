#pragma once
// LBD (paper eq. 8) and DDIM sampling. As in DiffusionDet, diffusion runs in box space: a box set
// b in [0,1]^{N x 4} (cxcywh) is the signal x0 = (2b - 1) * scale; forward diffusion
// x_s = sqrt(abar_s) x0 + sqrt(1 - abar_s) eps; the noised box is Box(x_s) = clamp((x_s / scale
// + 1) / 2, 0, 1) and the noised person box embedding is Z^s = LFEN(Box(x_s)). At inference
// x_S ~ N(0, I), so Z_T^S = LFEN(Box(x_S)). The cosine schedule is Nichol & Dhariwal's.
#include <torch/torch.h>

#include <random>
#include <vector>

namespace ldt::tracker::ldtrack {

/// Cosine schedule over `steps` steps: f(t) = cos(((t / S) + 0.008) / 1.008 * pi / 2)^2,
/// beta_s = min(1 - f(s + 1) / f(s), 0.999), abar_s = prod_{j <= s} (1 - beta_j), s = 0..S-1.
class CosineSchedule {
 public:
  explicit CosineSchedule(int steps);
  int Steps() const { return static_cast<int>(alpha_bar_.size()); }
  /// abar_s for s in [0, Steps()).
  double AlphaBar(int s) const { return alpha_bar_.at(s); }
  /// q(x_s | x0): sqrt(abar_s) x0 + sqrt(1 - abar_s) noise (eq. 8).
  torch::Tensor QSample(const torch::Tensor& x0, int s, const torch::Tensor& noise) const;
  /// One deterministic DDIM step (eta = 0) from x_s to x_next given the predicted x0;
  /// next < 0 returns x0.
  torch::Tensor DdimStep(const torch::Tensor& x_s, int s, int next, const torch::Tensor& x0) const;
  /// Time steps visited by `sampling_steps` DDIM steps, from S - 1 down; each paired with the next
  /// (-1 at the end). DiffusionDet's linspace(-1, S - 1, steps + 1), reversed.
  std::vector<std::pair<int, int>> SamplingPairs(int sampling_steps) const;

 private:
  std::vector<double> alpha_bar_;
};

/// Box signal: (2b - 1) * scale.
torch::Tensor BoxesToSignal(const torch::Tensor& boxes, double scale);
/// Inverse of BoxesToSignal with clamping to the valid range.
torch::Tensor SignalToBoxes(const torch::Tensor& signal, double scale);
/// Float tensor of standard normal draws from a seeded engine (deterministic across platforms
/// that share std::normal_distribution's algorithm; libstdc++ here).
torch::Tensor SeededNormal(std::mt19937_64& rng, at::IntArrayRef shape);
/// Ground-truth boxes [M, 4] padded to n with boxes drawn from N(0.5, (1/6)^2) (eq. 7); w, h of
/// the padding clamped to >= 1e-4; M > n keeps a random subset. Returns [n, 4].
torch::Tensor PadBoxes(const torch::Tensor& gt, int n, std::mt19937_64& rng);

}  // namespace ldt::tracker::ldtrack
