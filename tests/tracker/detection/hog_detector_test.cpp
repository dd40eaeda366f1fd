#include <gtest/gtest.h>

#include <opencv2/core.hpp>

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
    EXPECT_EQ(std::string(e.what()), "hog.scale must be > 1, got 1.000000");
  }
  const HogDetector detector(HogDetectorConfig{});
  EXPECT_THROW(detector.Detect(cv::Mat()), ldt::InputError);
}
