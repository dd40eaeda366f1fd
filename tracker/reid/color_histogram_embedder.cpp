#include "tracker/reid/color_histogram_embedder.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace ldt::tracker {

void ColorHistogramConfig::Validate() const {
  if (hue_bins < 1) throw InputError("color_histogram.hue_bins must be >= 1");
  if (saturation_bins < 1) throw InputError("color_histogram.saturation_bins must be >= 1");
  if (value_bins < 1) throw InputError("color_histogram.value_bins must be >= 1");
}

ColorHistogramEmbedder::ColorHistogramEmbedder(const ColorHistogramConfig& config)
    : config_(config) {
  config_.Validate();
}

int ColorHistogramEmbedder::Dimension() const {
  return 2 * config_.hue_bins * config_.saturation_bins * config_.value_bins;
}

std::vector<std::vector<float>> ColorHistogramEmbedder::Embed(const cv::Mat& image,
                                                              const std::vector<Box>& boxes) {
  LDT_CHECK(image.empty() || image.type() == CV_8UC3, "embedder needs a BGR 8-bit image");
  const int half_dim = Dimension() / 2;
  std::vector<std::vector<float>> out;
  out.reserve(boxes.size());
  for (const Box& box : boxes) {
    std::vector<float> v(Dimension(), 0.0f);
    // integer crop clipped to the image
    const PixelRect r = CoveringPixels(box, image.cols, image.rows);
    if (image.empty() || r.Width() < 1 || r.Height() < 2) {
      out.push_back(std::move(v));
      continue;
    }
    cv::Mat hsv;
    cv::cvtColor(image(cv::Rect(r.x1, r.y1, r.Width(), r.Height())), hsv, cv::COLOR_BGR2HSV);
    // count each half's pixels into (h, s, v) bins
    const int mid = hsv.rows / 2;
    for (int y = 0; y < hsv.rows; ++y) {
      const int offset = y < mid ? 0 : half_dim;
      const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
      for (int x = 0; x < hsv.cols; ++x) {
        // hue bins centred on red (bin 0 spans hue -half..+half a bin), so the wrap at 180
        // does not split reds into two bins
        const int h = ((2 * row[x][0] * config_.hue_bins + 180) / 360) % config_.hue_bins;
        const int s = row[x][1] * config_.saturation_bins / 256;
        const int val = row[x][2] * config_.value_bins / 256;
        ++v[offset + (h * config_.saturation_bins + s) * config_.value_bins + val];
      }
    }
    double norm = 0.0;
    for (float f : v) norm += static_cast<double>(f) * f;
    norm = std::sqrt(norm);
    for (float& f : v) f = static_cast<float>(f / norm);
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace ldt::tracker
