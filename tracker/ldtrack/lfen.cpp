#include "tracker/ldtrack/lfen.h"

#include <cmath>

namespace ldt::tracker::ldtrack {

torch::Tensor BoxSineEmbedding(const torch::Tensor& boxes, int dim) {
  const int per = dim / 4;
  auto k = torch::arange(per, boxes.options());
  auto dim_t = torch::pow(10000.0, 2.0 * torch::floor(k / 2) / per);
  auto p = (boxes * (2.0 * M_PI)).unsqueeze(-1) / dim_t;  // [..., 4, per]
  auto even = p.index({"...", torch::indexing::Slice(0, torch::indexing::None, 2)}).sin();
  auto odd = p.index({"...", torch::indexing::Slice(1, torch::indexing::None, 2)}).cos();
  return torch::stack({even, odd}, -1).flatten(-3);
}

LfenImpl::LfenImpl(int dim) : dim_(dim) {
  fc1_ = register_module("fc1", torch::nn::Linear(dim, dim));
  fc2_ = register_module("fc2", torch::nn::Linear(dim, dim));
  fc3_ = register_module("fc3", torch::nn::Linear(dim, dim));
}

torch::Tensor LfenImpl::forward(const torch::Tensor& boxes) {
  auto x = BoxSineEmbedding(boxes, dim_);
  x = torch::relu(fc1_(x));
  x = torch::relu(fc2_(x));
  return fc3_(x);
}

}  // namespace ldt::tracker::ldtrack
