#pragma once
// f_CNN of SFEN: a ResNet-18 (He et al. 2016) written in LibTorch, randomly initialised. Stem
// (7x7/2 conv, 3x3/2 max pool) and four stages of two basic blocks; GroupNorm replaces BatchNorm
// because training runs with batch size 1 from scratch (no pretrained statistics to freeze).
#include <torch/torch.h>

#include <vector>

namespace ldt::tracker::ldtrack {

/// The stem's 3x3 / stride 2 / padding 1 max pooling, [B, C, H, W] -> [B, C, ceil(H / 2),
/// ceil(W / 2)]: torch::max_pool2d. Without gradients on the CPU it pools a channels-last copy
/// (the same values in about a tenth of the NCHW kernel's time there); the result has x's memory
/// format.
torch::Tensor MaxPool3x3Stride2(const torch::Tensor& x);

/// One basic residual block: two 3x3 convolutions, identity or 1x1 projection shortcut.
class BasicBlockImpl : public torch::nn::Module {
 public:
  BasicBlockImpl(int in_channels, int out_channels, int stride);
  /// [B, in, H, W] -> [B, out, H / stride, W / stride].
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr}, shortcut_conv_{nullptr};
  torch::nn::GroupNorm norm1_{nullptr}, norm2_{nullptr}, shortcut_norm_{nullptr};
};
TORCH_MODULE(BasicBlock);

/// ResNet-18 trunk (no FC / softmax head: SFEN takes the last blocks' feature maps).
class ResNet18Impl : public torch::nn::Module {
 public:
  /// widths: channels of the four stages; levels: how many of the last stages to return.
  ResNet18Impl(const std::vector<int>& widths, int levels);
  /// [B, 3, H, W] (any memory format) -> the last `levels` stage maps, finest first (strides
  /// 4/8/16/32 for levels 4), contiguous. In eval mode without gradients on the CPU the stem runs
  /// channels-last: the same function, with floats that differ from the training path's by rounding
  /// (a few 1e-5 absolute).
  std::vector<torch::Tensor> forward(const torch::Tensor& image);
  /// Channels of each returned map, finest first.
  std::vector<int> OutputChannels() const;

 private:
  torch::nn::Conv2d stem_conv_{nullptr};
  torch::nn::GroupNorm stem_norm_{nullptr};
  std::vector<torch::nn::Sequential> stages_;
  std::vector<int> widths_;
  int levels_;
};
TORCH_MODULE(ResNet18);

}  // namespace ldt::tracker::ldtrack
