#pragma once
// LFEN (paper eq. 6): a three-layer MLP, hidden size D, from normalised boxes (cx, cy, w, h) to
// latents z in R^D. The box is first expanded by a fixed sine encoding (dim / 4 features per
// coordinate, no parameters) so that the MLP sees positions at several frequencies.
#include <torch/torch.h>

namespace ldt::tracker::ldtrack {

/// Sine encoding of normalised boxes: [..., 4] -> [..., dim] (dim / 4 per coordinate).
torch::Tensor BoxSineEmbedding(const torch::Tensor& boxes, int dim);

/// The latent feature encoder network.
class LfenImpl : public torch::nn::Module {
 public:
  explicit LfenImpl(int dim);
  /// boxes [..., 4] normalised cxcywh -> latents [..., D].
  torch::Tensor forward(const torch::Tensor& boxes);

 private:
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr}, fc3_{nullptr};
  int dim_;
};
TORCH_MODULE(Lfen);

}  // namespace ldt::tracker::ldtrack
