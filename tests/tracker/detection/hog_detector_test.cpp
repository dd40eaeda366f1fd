#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "tracker/detection/hog_detector.h"

using namespace ldt::tracker;

TEST(HogDetector, UniformImageHasNoPeople) {
  const HogDetector detector(HogDetectorConfig{});
  const cv::Mat gray(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  EXPECT_TRUE(detector.Detect(gray).empty());
}

TEST(HogDetector, RejectsBadConfigAndEmptyImage) {
  HogDetectorConfig c;
  c.scale = 1.0;
  try {
    HogDetector d(c);
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "hog.scale: must be > 1, got 1");
  }
  const HogDetector detector(HogDetectorConfig{});
  EXPECT_THROW(detector.Detect(cv::Mat()), ldt::InputError);
}

namespace {

// a rendered frame of the default scenario (back camera, frame 50) and its two fully visible
// people from gt.txt (full boxes, px)
cv::Mat RenderedFrame() {
  return cv::imread(std::string(LDTRACK_TEST_DATA_DIR) + "/hog/default_corridor_back_000050.jpg",
                    cv::IMREAD_COLOR);
}
const std::vector<Box> kPeople = {Box{344.43, 203.92, 46.06, 129.22},
                                  Box{304.77, 212.26, 30.27, 88.74}};

double BestIoU(const Box& person, const std::vector<Detection>& dets) {
  double best = 0.0;
  for (const Detection& d : dets) best = std::max(best, IoU(person, d.box));
  return best;
}

}  // namespace

TEST(HogDetector, WindowMarginCorrectionMakesBoxesFitRenderedPeople) {
  const cv::Mat frame = RenderedFrame();
  ASSERT_FALSE(frame.empty());
  HogDetectorConfig corrected;
  corrected.upscale = 2.0;
  HogDetectorConfig raw = corrected;
  raw.correct_window_margin = false;
  const std::vector<Detection> a = HogDetector(corrected).Detect(frame);
  const std::vector<Detection> b = HogDetector(raw).Detect(frame);
  ASSERT_EQ(a.size(), b.size());
  for (const Box& person : kPeople) {
    // the 64 x 128 window's margin keeps raw boxes below IoU 0.5 with the tight ground truth
    EXPECT_LT(BestIoU(person, b), 0.5);
    EXPECT_GE(BestIoU(person, a), 0.55);
  }
  // the correction is peopledetect.cpp's, applied in the upscaled image (cvRound there)
  for (size_t k = 0; k < a.size(); ++k) {
    const double s = corrected.upscale;
    const int x = static_cast<int>(std::lround(b[k].box.left * s)),
              w = static_cast<int>(std::lround(b[k].box.width * s));
    const int y = static_cast<int>(std::lround(b[k].box.top * s)),
              h = static_cast<int>(std::lround(b[k].box.height * s));
    EXPECT_DOUBLE_EQ(a[k].box.left, (x + cvRound(w * 0.1)) / s);
    EXPECT_DOUBLE_EQ(a[k].box.top, (y + cvRound(h * 0.07)) / s);
    EXPECT_DOUBLE_EQ(a[k].box.width, cvRound(w * 0.8) / s);
    EXPECT_DOUBLE_EQ(a[k].box.height, cvRound(h * 0.8) / s);
    EXPECT_DOUBLE_EQ(a[k].score, b[k].score);
  }
}
