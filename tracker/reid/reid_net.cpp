#include "tracker/reid/reid_net.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/progress_bar.h"
#include "tracker/reid/embedder_factory.h"
#include "tracker/runtime/compute_device.h"

namespace ldt::tracker {
namespace {

namespace nn = torch::nn;

// appends conv 3x3 + batch norm + ReLU to `seq`
void AddConvBlock(nn::Sequential& seq, int in, int out, int stride) {
  seq->push_back(nn::Conv2d(nn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(false)));
  seq->push_back(nn::BatchNorm2d(out));
  seq->push_back(nn::ReLU(nn::ReLUOptions(true)));
}

// one BGR 8-bit crop (already 128 x 64) into a (3, 128, 64) RGB float slice in [-1, 1]
void WriteCrop(const cv::Mat& crop_bgr, torch::Tensor slice) {
  cv::Mat rgb;
  cv::cvtColor(crop_bgr, rgb, cv::COLOR_BGR2RGB);
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3, 2.0 / 255.0, -1.0);
  const torch::Tensor hwc =
      torch::from_blob(f.data, {kReidCropHeight, kReidCropWidth, 3}, torch::kFloat32);
  slice.copy_(hwc.permute({2, 0, 1}));
}

}  // namespace

ReidNetImpl::ReidNetImpl(const ReidNetOptions& options) : options_(options) {
  const int c = options.base_channels;
  // 128x64 -> stem 64x32 -> 32x16 -> 16x8
  features_ = nn::Sequential();
  AddConvBlock(features_, 3, c, 2);
  AddConvBlock(features_, c, c, 1);
  features_->push_back(nn::MaxPool2d(2));
  AddConvBlock(features_, c, 2 * c, 1);
  features_->push_back(nn::MaxPool2d(2));
  AddConvBlock(features_, 2 * c, 4 * c, 1);
  AddConvBlock(features_, 4 * c, 4 * c, 1);
  features_->push_back(nn::AdaptiveAvgPool2d(1));
  projection_ = nn::Linear(4 * c, options.embedding_dim);
  register_module("features", features_);
  register_module("projection", projection_);
}

torch::Tensor ReidNetImpl::forward(torch::Tensor crops) {
  torch::Tensor x = features_->forward(crops).flatten(1);
  x = projection_->forward(x);
  return torch::nn::functional::normalize(x, torch::nn::functional::NormalizeFuncOptions().dim(1));
}

torch::Tensor CropsToTensor(const cv::Mat& image, const std::vector<Box>& boxes,
                            std::vector<char>* empty) {
  torch::Tensor out =
      torch::zeros({static_cast<int64_t>(boxes.size()), 3, kReidCropHeight, kReidCropWidth});
  if (empty) empty->assign(boxes.size(), 0);
  for (size_t k = 0; k < boxes.size(); ++k) {
    const PixelRect r = CoveringPixels(boxes[k], image.cols, image.rows);
    if (r.Width() < 1 || r.Height() < 1) {
      if (empty) (*empty)[k] = 1;
      continue;
    }
    cv::Mat crop;
    cv::resize(image(cv::Rect(r.x1, r.y1, r.Width(), r.Height())), crop,
               cv::Size(kReidCropWidth, kReidCropHeight), 0, 0, cv::INTER_LINEAR);
    WriteCrop(crop, out[static_cast<int64_t>(k)]);
  }
  return out;
}

torch::Tensor CropImagesToTensor(const std::vector<cv::Mat>& crops) {
  torch::Tensor out =
      torch::zeros({static_cast<int64_t>(crops.size()), 3, kReidCropHeight, kReidCropWidth});
  for (size_t k = 0; k < crops.size(); ++k) {
    LDT_CHECK(crops[k].type() == CV_8UC3, "crop " << k << " is not BGR 8-bit");
    cv::Mat crop = crops[k];
    if (crop.rows != kReidCropHeight || crop.cols != kReidCropWidth)
      cv::resize(crops[k], crop, cv::Size(kReidCropWidth, kReidCropHeight), 0, 0, cv::INTER_LINEAR);
    WriteCrop(crop, out[static_cast<int64_t>(k)]);
  }
  return out;
}

void SaveReidNet(ReidNet& net, const std::string& path) {
  torch::serialize::OutputArchive archive;
  net->save(archive);
  std::ostringstream os;
  archive.save_to(os);
  const std::string bytes = os.str();
  WriteFileAtomic(path, bytes);
}

ReidNet LoadReidNet(const std::string& path, const ReidNetOptions& options) {
  if (!std::filesystem::exists(path))
    throw InputError(path + ": re-identification weights file missing");
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0)
    throw InputError(path + ": an empty file (0 bytes), not ReidNet weights");
  ReidNet net(options);
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    net->load(archive);
  } catch (const c10::Error& e) {
    throw InputError(path + ": not a ReidNet weights file (" +
                     std::string(e.what_without_backtrace()) + ")");
  }
  net->eval();
  return net;
}

ReidNetEmbedder::ReidNetEmbedder(ReidNet net, torch::Device device)
    : net_(std::move(net)), device_(device) {
  net_->to(device_);
  net_->eval();
}

std::vector<std::vector<float>> ReidNetEmbedder::Embed(const cv::Mat& image,
                                                       const std::vector<Box>& boxes) {
  std::vector<std::vector<float>> out;
  if (boxes.empty()) return out;
  LDT_CHECK(image.type() == CV_8UC3, "embedder needs a BGR 8-bit image");
  torch::NoGradGuard no_grad;
  std::vector<char> empty;
  const torch::Tensor batch = CropsToTensor(image, boxes, &empty).to(device_);
  const torch::Tensor emb = net_->forward(batch).to(torch::kCPU).contiguous();
  const int dim = Dimension();
  const float* data = emb.data_ptr<float>();
  for (size_t k = 0; k < boxes.size(); ++k) {
    if (empty[k])
      out.emplace_back(dim, 0.0f);
    else
      out.emplace_back(data + k * dim, data + (k + 1) * dim);
  }
  return out;
}

std::unique_ptr<Embedder> MakeReidNetEmbedder(const std::string& weights_path) {
  return std::make_unique<ReidNetEmbedder>(LoadReidNet(weights_path), ComputeDevice());
}

void ReidTrainConfig::Validate() const {
  if (steps < 1) throw InputError("reid_train.steps must be >= 1");
  if (batch_size < 2) throw InputError("reid_train.batch_size must be >= 2");
  if (!(learning_rate > 0.0)) throw InputError("reid_train.learning_rate must be > 0");
  if (!(weight_decay >= 0.0)) throw InputError("reid_train.weight_decay must be >= 0");
  if (!(cosine_scale > 0.0)) throw InputError("reid_train.cosine_scale must be > 0");
}

ReidTrainResult TrainReidNet(const std::vector<ReidSample>& samples,
                             const ReidTrainConfig& config) {
  config.Validate();
  std::set<int> ids;
  for (const ReidSample& s : samples) ids.insert(s.identity);
  if (ids.size() < 2)
    throw InputError("reid training needs crops of at least 2 identities, got " +
                     std::to_string(ids.size()));
  const int num_ids = *ids.rbegin() + 1;

  // all crops once as uint8 (N, 3, 128, 64), labels (N)
  const int64_t n = static_cast<int64_t>(samples.size());
  torch::Tensor images = torch::empty({n, 3, kReidCropHeight, kReidCropWidth}, torch::kUInt8);
  torch::Tensor labels = torch::empty({n}, torch::kLong);
  for (int64_t k = 0; k < n; ++k) {
    cv::Mat crop = samples[k].crop;
    if (crop.rows != kReidCropHeight || crop.cols != kReidCropWidth)
      cv::resize(samples[k].crop, crop, cv::Size(kReidCropWidth, kReidCropHeight));
    cv::Mat rgb;
    cv::cvtColor(crop, rgb, cv::COLOR_BGR2RGB);
    images[k].copy_(torch::from_blob(rgb.data, {kReidCropHeight, kReidCropWidth, 3}, torch::kUInt8)
                        .permute({2, 0, 1}));
    labels[k] = samples[k].identity;
  }

  torch::manual_seed(config.seed);
  ReidTrainResult result;
  result.net = ReidNet(ReidNetOptions{});
  result.identities = static_cast<int>(ids.size());
  // cosine softmax classifier: logits = scale * <normalise(W_c), embedding>
  torch::Tensor class_weights = torch::randn({num_ids, result.net->embedding_dim()}) * 0.01;
  class_weights.set_requires_grad(true);
  std::vector<torch::Tensor> params = result.net->parameters();
  params.push_back(class_weights);
  torch::optim::Adam optimizer(
      params, torch::optim::AdamOptions(config.learning_rate).weight_decay(config.weight_decay));
  result.net->train();

  std::mt19937_64 rng(config.seed);
  std::uniform_int_distribution<int64_t> pick(0, n - 1);
  std::bernoulli_distribution flip(0.5);
  ProgressBar bar("reid", config.steps, "steps/s");
  for (int step = 0; step < config.steps; ++step) {
    // sample a batch, scale to [-1, 1], mirror half when asked
    std::vector<int64_t> index(config.batch_size);
    for (int64_t& i : index) i = pick(rng);
    const torch::Tensor idx = torch::tensor(index, torch::kLong);
    torch::Tensor batch = images.index_select(0, idx).to(torch::kFloat32) * (2.0 / 255.0) - 1.0;
    if (config.horizontal_flip)
      for (int b = 0; b < config.batch_size; ++b)
        if (flip(rng)) batch[b] = batch[b].flip({2});
    const torch::Tensor target = labels.index_select(0, idx);

    const torch::Tensor emb = result.net->forward(batch);
    const torch::Tensor w = torch::nn::functional::normalize(
        class_weights, torch::nn::functional::NormalizeFuncOptions().dim(1));
    const torch::Tensor logits = config.cosine_scale * emb.matmul(w.t());
    const torch::Tensor loss = torch::nn::functional::cross_entropy(logits, target);
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    const double value = loss.item<double>();
    if (!std::isfinite(value))
      throw InputError("reid training: loss became " + std::to_string(value) + " at step " +
                       std::to_string(step) + " (lower reid_train.learning_rate)");
    result.losses.push_back(value);
    if (config.show_progress) {
      std::ostringstream status;
      status << "loss " << value;
      bar.Update(step + 1, status.str());
    }
  }
  if (config.show_progress) bar.Finish();
  result.net->eval();
  if (!config.output_path.empty()) SaveReidNet(result.net, config.output_path);
  return result;
}

}  // namespace ldt::tracker
