#pragma once
// HogDetector: OpenCV's HOG + linear SVM people detector (Dalal & Triggs 2005), the classical
// detector of the paper's related work. Its 64 x 128 window finds people >= 128 px tall; set
// upscale > 1 to find smaller ones (at quadratic cost).
#include <memory>
#include <vector>

#include "common/config_fields.h"
#include "tracker/core/types.h"

namespace ldt::tracker {

struct HogDetectorConfig {
  double hit_threshold = 0.0;
  double scale = 1.05;
  int win_stride_px = 8;
  int padding_px = 8;
  double group_threshold = 2.0;
  double upscale = 1.0;
  double score_slope = 2.0;
  double score_offset = 0.5;
  bool correct_window_margin = true;
  double margin_left_fraction = 0.1;
  double margin_top_fraction = 0.07;
  double kept_width_fraction = 0.8;
  double kept_height_fraction = 0.8;

  /// The fields, their ranges and meaning (common/config_fields.h).
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("hit_threshold", &hit_threshold, AnyValue(),
      "SVM margin a window needs (detectMultiScale hitThreshold)");
    v("scale", &scale, Above(1), "pyramid scale step");
    v("win_stride_px", &win_stride_px, AtLeast(1), "window stride (px)");
    v("padding_px", &padding_px, AtLeast(0), "image padding (px)");
    v("group_threshold", &group_threshold, AtLeast(0),
      "detectMultiScale finalThreshold (window grouping)");
    v("upscale", &upscale, Above(0), "image resize factor before detection (boxes mapped back)");
    v("score_slope", &score_slope, Above(0),
      "score = logistic(score_slope * (weight - score_offset))");
    v("score_offset", &score_offset, AnyValue(), "see score_slope");
    // The 64 x 128 window pads the person; OpenCV's samples/cpp/peopledetect.cpp shrinks each found
    // window to the person: x += 0.1 w, y += 0.07 h, w *= 0.8, h *= 0.8 (rounded as cvRound does).
    v("correct_window_margin", &correct_window_margin, AnyValue(),
      "shrink each window to the person as peopledetect.cpp does (false keeps the raw window)");
    v("margin_left_fraction", &margin_left_fraction, Closed(0, 1),
      "of the window width, added to x");
    v("margin_top_fraction", &margin_top_fraction, Closed(0, 1),
      "of the window height, added to y");
    v("kept_width_fraction", &kept_width_fraction, OpenClosed(0, 1), "of the window width");
    v("kept_height_fraction", &kept_height_fraction, OpenClosed(0, 1), "of the window height");
  }
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

class HogDetector {
 public:
  explicit HogDetector(const HogDetectorConfig& config);
  ~HogDetector();
  /// People in a BGR 8-bit image: boxes in px of that image (window margin removed unless
  /// correct_window_margin is false), SVM weights mapped to [0, 1] scores.
  std::vector<Detection> Detect(const cv::Mat& image) const;

 private:
  struct Impl;
  HogDetectorConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ldt::tracker
