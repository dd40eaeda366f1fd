#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "common/error.h"
#include "tracker/reid/embedder_factory.h"
#include "tracker/reid/reid_net.h"

using namespace ldt::tracker;

TEST(ReidNet, OutputShapeAndUnitNorm) {
  torch::manual_seed(3);
  ReidNet net;
  net->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor out = net->forward(torch::randn({5, 3, 128, 64}));
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{5, 128}));
  const torch::Tensor norms = out.norm(2, 1);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(norms[k].item<double>(), 1.0, 1e-5);
}

TEST(ReidNet, EmbedderBatchesCropsAndSavesLoadsIdentically) {
  torch::manual_seed(4);
  ReidNet net;
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("reid_net_test_" + std::to_string(::getpid()) + ".pt");
  SaveReidNet(net, path.string());
  cv::Mat image(240, 320, CV_8UC3);
  cv::randu(image, 0, 255);
  const std::vector<Box> boxes = {Box{10, 10, 40, 100}, Box{100, 50, 50, 120}, Box{500, 0, 10, 10}};
  ReidNetEmbedder a(net, torch::kCPU);
  const auto ea = a.Embed(image, boxes);
  const auto eb = MakeEmbedder(path.string())->Embed(image, boxes);
  std::filesystem::remove(path);
  ASSERT_EQ(ea.size(), 3u);
  ASSERT_EQ(ea[0].size(), 128u);
  double norm = 0;
  for (float v : ea[1]) norm += v * v;
  EXPECT_NEAR(norm, 1.0, 1e-5);
  for (float v : ea[2]) EXPECT_EQ(v, 0.0f);  // box outside the image
  for (int k = 0; k < 2; ++k)
    for (int d = 0; d < 128; ++d) EXPECT_FLOAT_EQ(ea[k][d], eb[k][d]);
}

TEST(ReidNet, LoadRejectsABadFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("reid_bad_" + std::to_string(::getpid()) + ".pt");
  { std::ofstream(path) << "not a model"; }
  try {
    LoadReidNet(path.string());
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": not a ReidNet weights file"),
              std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(ReidNet, TrainingLowersTheLossOnFourIdentities) {
  at::set_num_threads(2);
  // four identities told apart by shirt colour, crops with noise
  const cv::Scalar shirts[4] = {{30, 30, 220}, {220, 40, 30}, {40, 200, 40}, {200, 200, 200}};
  std::mt19937 rng(5);
  std::vector<ReidSample> samples;
  for (int id = 0; id < 4; ++id)
    for (int k = 0; k < 8; ++k) {
      cv::Mat crop(128, 64, CV_8UC3, cv::Scalar(90, 90, 90));
      cv::rectangle(crop, cv::Rect(8, 8 + k % 3, 48, 56), shirts[id], cv::FILLED);
      cv::Mat noise(128, 64, CV_8UC3);
      cv::randu(noise, 0, 30);
      crop += noise;
      samples.push_back(ReidSample{crop, id});
    }
  ReidTrainConfig config;
  config.steps = 20;
  config.batch_size = 8;
  config.show_progress = false;
  const ReidTrainResult result = TrainReidNet(samples, config);
  ASSERT_EQ(result.losses.size(), 20u);
  EXPECT_EQ(result.identities, 4);
  double first = 0, last = 0;
  for (int k = 0; k < 4; ++k) first += result.losses[k], last += result.losses[16 + k];
  EXPECT_LT(last, 0.6 * first);
}

TEST(ReidNet, TrainingNeedsTwoIdentities) {
  std::vector<ReidSample> samples = {ReidSample{cv::Mat(128, 64, CV_8UC3, cv::Scalar(1, 2, 3)), 0}};
  try {
    TrainReidNet(samples, ReidTrainConfig{});
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "reid training needs crops of at least 2 identities, got 1");
  }
}
