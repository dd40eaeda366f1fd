#pragma once
// HogDetector: OpenCV's HOG + linear SVM people detector (Dalal & Triggs 2005), the classical
// detector of the paper's related work. Its 64 x 128 window finds people >= 128 px tall; set
// upscale > 1 to find smaller ones (at quadratic cost).
#include <memory>
#include <vector>

#include "tracker/core/types.h"

namespace ldt::tracker {

struct HogDetectorConfig {
  double hit_threshold = 0.0;    // SVM margin a window needs (detectMultiScale hitThreshold)
  double scale = 1.05;           // pyramid scale step (> 1)
  int win_stride_px = 8;         // window stride
  int padding_px = 8;            // image padding
  double group_threshold = 2.0;  // detectMultiScale finalThreshold (window grouping)
  double upscale = 1.0;          // image resize factor before detection (boxes mapped back)
  double score_slope = 2.0;      // score = logistic(score_slope * (weight - score_offset))
  double score_offset = 0.5;
  // The 64 x 128 window pads the person; OpenCV's samples/cpp/peopledetect.cpp shrinks each found
  // window to the person: x += 0.1 w, y += 0.07 h, w *= 0.8, h *= 0.8 (rounded as cvRound does).
  bool correct_window_margin = true;  // false keeps the raw window
  double margin_left_fraction = 0.1;  // of the window width, added to x
  double margin_top_fraction = 0.07;  // of the window height, added to y
  double kept_width_fraction = 0.8;   // of the window width
  double kept_height_fraction = 0.8;  // of the window height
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
