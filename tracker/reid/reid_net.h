#pragma once
// ReidNet: a small re-identification CNN in LibTorch for DeepSORT's appearance term. Input
// (N, 3, 128, 64) RGB crops scaled to [-1, 1]; output (N, 128) L2-normalised embeddings.
// Architecture: a stride-2 stem and four 3x3 conv + batch-norm + ReLU blocks (32-32-64-128
// channels, max-pooling between), global average pooling, a linear projection, L2 normalisation.
// Trained with a cosine softmax over identities (Wojke & Bewley 2018 style) by TrainReidNet.
#include <torch/torch.h>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "tracker/reid/embedder.h"
#include "tracker/reid/reid_dataset.h"

namespace ldt::tracker {

constexpr int kReidCropHeight = 128;  // px
constexpr int kReidCropWidth = 64;    // px

struct ReidNetOptions {
  int embedding_dim = 128;
  int base_channels = 32;
};

class ReidNetImpl : public torch::nn::Module {
 public:
  explicit ReidNetImpl(const ReidNetOptions& options = ReidNetOptions{});
  /// (N, 3, 128, 64) float -> (N, embedding_dim) unit-norm rows.
  torch::Tensor forward(torch::Tensor crops);
  int embedding_dim() const { return options_.embedding_dim; }

 private:
  ReidNetOptions options_;
  torch::nn::Sequential features_{nullptr};
  torch::nn::Linear projection_{nullptr};
};
TORCH_MODULE(ReidNet);

/// Crops `boxes` (px, clipped) from a BGR image into a (N, 3, 128, 64) float tensor in [-1, 1];
/// *empty (when given) marks boxes without pixels inside the image (their slice is zero).
torch::Tensor CropsToTensor(const cv::Mat& image, const std::vector<Box>& boxes,
                            std::vector<char>* empty = nullptr);
/// Same for ready crops (any size, BGR 8-bit; resized to 128 x 64).
torch::Tensor CropImagesToTensor(const std::vector<cv::Mat>& crops);

/// Writes the network's parameters and buffers (torch::save format) atomically to `path`.
void SaveReidNet(ReidNet& net, const std::string& path);
/// Loads weights written by SaveReidNet; ldt::InputError naming the file if missing or unreadable.
ReidNet LoadReidNet(const std::string& path, const ReidNetOptions& options = ReidNetOptions{});

/// Embedder backed by a ReidNet in eval mode on `device`.
class ReidNetEmbedder : public Embedder {
 public:
  ReidNetEmbedder(ReidNet net, torch::Device device);
  /// One forward pass over the batch of crops.
  std::vector<std::vector<float>> Embed(const cv::Mat& image,
                                        const std::vector<Box>& boxes) override;
  int Dimension() const override { return net_->embedding_dim(); }
  std::string Name() const override { return "reid_net"; }

 private:
  ReidNet net_;
  torch::Device device_;
};

struct ReidTrainConfig {
  int steps = 3000;             // optimizer steps
  int batch_size = 64;          // crops per step
  double learning_rate = 1e-3;  // Adam
  double weight_decay = 5e-4;
  double cosine_scale = 16.0;   // logit scale of the cosine softmax classifier
  bool horizontal_flip = true;  // augmentation: mirror half of the crops
  uint64_t seed = 1;            // sampling, augmentation and initialisation
  std::string output_path;      // weights file written at the end (empty = not written)
  bool show_progress = true;    // progress bar on stderr with the loss
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

struct ReidTrainResult {
  ReidNet net{nullptr};
  std::vector<double> losses;  // mean cross-entropy per step
  int identities = 0;
};

/// Trains a ReidNet with a cosine softmax over the samples' identities (>= 2 needed, else
/// ldt::InputError). Deterministic for a given seed on one thread count.
ReidTrainResult TrainReidNet(const std::vector<ReidSample>& samples, const ReidTrainConfig& config);

}  // namespace ldt::tracker
