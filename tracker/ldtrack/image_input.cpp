#include "tracker/ldtrack/image_input.h"

#include <torch/torch.h>

#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace ldt::tracker::ldtrack {

torch::Tensor ImageToInput(const cv::Mat& bgr, int width, int height,
                           const std::optional<ImageAugmentation>& augmentation) {
  LDT_CHECK(!bgr.empty() && bgr.type() == CV_8UC3, "expected a BGR 8-bit image");
  cv::Mat resized;
  cv::resize(bgr, resized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  if (augmentation && augmentation->flip) cv::flip(resized, resized, 1);
  cv::Mat rgb;
  cv::cvtColor(resized, rgb, cv::COLOR_BGR2RGB);
  auto t = torch::from_blob(rgb.data, {rgb.rows, rgb.cols, 3}, torch::kUInt8)
               .permute({2, 0, 1})
               .to(torch::kFloat)
               .div(255.0);
  if (augmentation) {  // photometric jitter: contrast around the mean, then brightness scale
    const double mean_value = t.mean().item<double>();
    t = ((t - mean_value) * augmentation->contrast + mean_value) * augmentation->brightness;
    t = t.clamp(0.0, 1.0);
  }
  const auto mean = torch::tensor({0.485f, 0.456f, 0.406f}).view({3, 1, 1});
  const auto std = torch::tensor({0.229f, 0.224f, 0.225f}).view({3, 1, 1});
  // HWC pixels are channels-last already: no copy into NCHW (the ResNet makes what it needs)
  return ((t - mean) / std).unsqueeze(0).contiguous(torch::MemoryFormat::ChannelsLast);
}

}  // namespace ldt::tracker::ldtrack
