#include "tracker/detection/hog_detector.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "common/error.h"

namespace ldt::tracker {

struct HogDetector::Impl {
  cv::HOGDescriptor hog;
};

void HogDetectorConfig::Validate() const {
  ValidateFields(*this, "hog");
}

HogDetector::HogDetector(const HogDetectorConfig& config)
    : config_(config), impl_(std::make_unique<Impl>()) {
  config_.Validate();
  impl_->hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

HogDetector::~HogDetector() = default;

std::vector<Detection> HogDetector::Detect(const cv::Mat& image) const {
  if (image.empty()) throw InputError("hog detector: empty image");
  LDT_CHECK(image.type() == CV_8UC3, "hog detector needs a BGR 8-bit image");
  cv::Mat input = image;
  if (config_.upscale != 1.0)
    cv::resize(image, input, cv::Size(), config_.upscale, config_.upscale, cv::INTER_LINEAR);
  std::vector<cv::Rect> found;
  std::vector<double> weights;
  impl_->hog.detectMultiScale(input, found, weights, config_.hit_threshold,
                              cv::Size(config_.win_stride_px, config_.win_stride_px),
                              cv::Size(config_.padding_px, config_.padding_px), config_.scale,
                              config_.group_threshold);
  std::vector<Detection> out;
  for (size_t k = 0; k < found.size(); ++k) {
    const double s = 1.0 / config_.upscale;
    cv::Rect window = found[k];
    if (config_.correct_window_margin) {
      // peopledetect.cpp's order: shift by the margin, then keep the person's part
      window.x += cvRound(window.width * config_.margin_left_fraction);
      window.width = cvRound(window.width * config_.kept_width_fraction);
      window.y += cvRound(window.height * config_.margin_top_fraction);
      window.height = cvRound(window.height * config_.kept_height_fraction);
    }
    const cv::Rect r = window & cv::Rect(0, 0, input.cols, input.rows);
    if (r.width <= 0 || r.height <= 0) continue;
    const double w = k < weights.size() ? weights[k] : 0.0;
    const double score = 1.0 / (1.0 + std::exp(-config_.score_slope * (w - config_.score_offset)));
    out.push_back(Detection{Box{r.x * s, r.y * s, r.width * s, r.height * s}, score, 1, {}});
  }
  return out;
}

}  // namespace ldt::tracker
