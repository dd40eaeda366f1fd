#pragma once
// The fallback appearance embedding: HSV colour histograms of the upper and lower half of a person
// crop (shirt and trousers), concatenated and L2-normalised. No training; it separates people by
// clothing colour and is blind to texture and shape.
#include "tracker/reid/embedder.h"

namespace ldt::tracker {

struct ColorHistogramConfig {
  int hue_bins = 8;         // over OpenCV's hue range [0, 180), bin 0 centred on red
  int saturation_bins = 3;  // over [0, 256)
  int value_bins = 3;       // over [0, 256)
  /// Throws ldt::InputError naming the field if a bin count is < 1.
  void Validate() const;
};

class ColorHistogramEmbedder : public Embedder {
 public:
  explicit ColorHistogramEmbedder(const ColorHistogramConfig& config);
  /// 2 x hue_bins x saturation_bins x value_bins floats per box (upper half, then lower half).
  std::vector<std::vector<float>> Embed(const cv::Mat& image,
                                        const std::vector<Box>& boxes) override;
  int Dimension() const override;
  std::string Name() const override { return "color_histogram"; }

 private:
  ColorHistogramConfig config_;
};

}  // namespace ldt::tracker
