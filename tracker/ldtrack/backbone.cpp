#include "tracker/ldtrack/backbone.h"

#include <string>

namespace ldt::tracker::ldtrack {
namespace {

torch::nn::GroupNorm Norm(int channels) {
  return torch::nn::GroupNorm(torch::nn::GroupNormOptions(8, channels));
}

torch::nn::Conv2d Conv(int in, int out, int kernel, int stride) {
  return torch::nn::Conv2d(
      torch::nn::Conv2dOptions(in, out, kernel).stride(stride).padding(kernel / 2).bias(false));
}

}  // namespace

torch::Tensor MaxPool3x3Stride2(const torch::Tensor& x) {
  if (torch::GradMode::is_enabled() || !x.device().is_cpu()) return torch::max_pool2d(x, 3, 2, 1);
  const auto pooled = torch::max_pool2d(x.contiguous(torch::MemoryFormat::ChannelsLast), 3, 2, 1);
  return pooled.contiguous(x.suggest_memory_format());
}

BasicBlockImpl::BasicBlockImpl(int in_channels, int out_channels, int stride) {
  conv1_ = register_module("conv1", Conv(in_channels, out_channels, 3, stride));
  norm1_ = register_module("norm1", Norm(out_channels));
  conv2_ = register_module("conv2", Conv(out_channels, out_channels, 3, 1));
  norm2_ = register_module("norm2", Norm(out_channels));
  if (stride != 1 || in_channels != out_channels) {
    shortcut_conv_ = register_module("shortcut_conv", Conv(in_channels, out_channels, 1, stride));
    shortcut_norm_ = register_module("shortcut_norm", Norm(out_channels));
  }
  for (auto& conv : {conv1_, conv2_}) {
    torch::nn::init::kaiming_normal_(conv->weight, 0.0, torch::kFanOut, torch::kReLU);
  }
}

torch::Tensor BasicBlockImpl::forward(const torch::Tensor& x) {
  // In place: neither GroupNorm's nor the sum's backward needs the tensor that is overwritten,
  // and ReLU's needs only its result, so training's gradients are unchanged and no map is
  // allocated twice.
  auto y = norm1_(conv1_(x)).relu_();
  y = norm2_(conv2_(y));
  y.add_(shortcut_conv_ ? shortcut_norm_(shortcut_conv_(x)) : x);
  return y.relu_();
}

ResNet18Impl::ResNet18Impl(const std::vector<int>& widths, int levels)
    : widths_(widths), levels_(levels) {
  stem_conv_ = register_module(
      "stem_conv", torch::nn::Conv2d(
                       torch::nn::Conv2dOptions(3, widths[0], 7).stride(2).padding(3).bias(false)));
  stem_norm_ = register_module("stem_norm", Norm(widths[0]));
  torch::nn::init::kaiming_normal_(stem_conv_->weight, 0.0, torch::kFanOut, torch::kReLU);
  int in = widths[0];
  for (int s = 0; s < 4; ++s) {
    torch::nn::Sequential stage;
    stage->push_back(BasicBlock(in, widths[s], s == 0 ? 1 : 2));
    stage->push_back(BasicBlock(widths[s], widths[s], 1));
    stages_.push_back(register_module("layer" + std::to_string(s + 1), stage));
    in = widths[s];
  }
}

std::vector<torch::Tensor> ResNet18Impl::forward(const torch::Tensor& image) {
  // CPU inference (eval mode, no gradients) runs the stem channels-last, where oneDNN's 3-channel
  // 7x7 convolution and the max pooling are several times faster than in NCHW (ImageToInput's
  // tensor is channels-last already); the four stages are as fast or faster in NCHW. Training,
  // its no-gradient previous-frame pass included, keeps NCHW throughout, so its steps, and the
  // committed weights' training run, stay bit-identical.
  const bool fast = !is_training() && !torch::GradMode::is_enabled() && image.device().is_cpu();
  torch::Tensor x;
  if (fast) {
    x = stem_norm_(stem_conv_(image.contiguous(torch::MemoryFormat::ChannelsLast))).relu_();
    x = MaxPool3x3Stride2(x).contiguous();
  } else {
    x = MaxPool3x3Stride2(stem_norm_(stem_conv_(image.contiguous())).relu_());
  }
  std::vector<torch::Tensor> maps;
  for (int s = 0; s < 4; ++s) {
    x = stages_[s]->forward(x);
    if (s >= 4 - levels_) maps.push_back(x);
  }
  return maps;
}

std::vector<int> ResNet18Impl::OutputChannels() const {
  return std::vector<int>(widths_.end() - levels_, widths_.end());
}

}  // namespace ldt::tracker::ldtrack
