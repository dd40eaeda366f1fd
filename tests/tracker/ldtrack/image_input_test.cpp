// The one image conversion behind training and inference: the inference input is ImageToInput's,
// a training frame without augmentation sees the same input, and the flip mirrors it.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <opencv2/core.hpp>

#include "common/error.h"
#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/image_input.h"
#include "tracker/ldtrack/mot_data.h"
#include "tracker/ldtrack/network.h"

namespace ldt::tracker::ldtrack {
namespace {

cv::Mat RandomImage(int width, int height) {
  cv::Mat img(height, width, CV_8UC3);
  cv::theRNG().state = 12345;
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
  return img;
}

TEST(ImageInput, InferenceAndTrainingSeeTheSameInput) {
  const LdTrackConfig config = LdTrackConfig::Profile("tiny");
  const cv::Mat img = RandomImage(160, 120);
  LdTrackNet net(config.model);
  const torch::Tensor inference = net->Preprocess(img, torch::kCPU);
  EXPECT_TRUE(torch::equal(inference,
                           ImageToInput(img, config.model.input_width, config.model.input_height)));
  ASSERT_EQ(inference.sizes(),
            (std::vector<int64_t>{1, 3, config.model.input_height, config.model.input_width}));
  // the pixels' own HWC order: the ResNet's channels-last stem reads it without a copy
  EXPECT_TRUE(inference.is_contiguous(torch::MemoryFormat::ChannelsLast));
  // a training frame without flip and with neutral jitter: the same input up to float rounding
  const TrainingFrame frame = MakeTrainingFrame(img, {}, config, false, 1.0, 1.0);
  EXPECT_TRUE(torch::allclose(frame.image, inference, 0.0, 1e-5));
}

TEST(ImageInput, FlipMirrorsAndJitterIsClamped) {
  const cv::Mat img = RandomImage(64, 48);
  const torch::Tensor plain = ImageToInput(img, 32, 24, ImageAugmentation{});
  const torch::Tensor flipped = ImageToInput(img, 32, 24, ImageAugmentation{true, 1.0, 1.0});
  EXPECT_TRUE(torch::equal(flipped, plain.flip({3})));
  // a brightness x10 saturates every channel at the top of [0, 1]: (1 - mean) / std per channel
  const torch::Tensor bright = ImageToInput(img, 32, 24, ImageAugmentation{false, 10.0, 1.0});
  const torch::Tensor top = (torch::ones({3}) - torch::tensor({0.485f, 0.456f, 0.406f})) /
                            torch::tensor({0.229f, 0.224f, 0.225f});
  EXPECT_LE((bright.amax({0, 2, 3}) - top).abs().max().item<float>(), 1e-6);
}

TEST(ImageInput, RejectsAnImageThatIsNotBgr) {
  EXPECT_THROW(ImageToInput(cv::Mat(), 32, 24), InternalError);
  EXPECT_THROW(ImageToInput(cv::Mat(24, 32, CV_8UC1, cv::Scalar(0)), 32, 24), InternalError);
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
