// What the final image shows of a person (sim/ground_truth/image_appearance.h) on synthetic
// images with a known segmentation: a bright person on a dark background, the same scene made
// dark and noisy, gain invariance of the contrast, and the ring excluding only the person.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <vector>

#include "sim/ground_truth/image_appearance.h"

using ldt::sim::EstimateImageNoise;
using ldt::sim::ImageAppearance;

namespace {

constexpr int kW = 160, kH = 120;
const cv::Rect kPerson(60, 20, 30, 80);

// a grey background and a person rectangle of grey `person` (with a darker "trousers" half when
// `textured`), times `gain`, plus Gaussian noise of `sigma` grey levels
cv::Mat Scene(double background, double person, double gain, double sigma, bool textured = false) {
  cv::Mat value(kH, kW, CV_32FC3, cv::Scalar::all(background));
  value(kPerson).setTo(cv::Scalar::all(person));
  if (textured) {
    const cv::Rect legs(kPerson.x, kPerson.y + kPerson.height / 2, kPerson.width,
                        kPerson.height / 2);
    value(legs).setTo(cv::Scalar::all(person * 0.5));
  }
  value *= gain;
  if (sigma > 0) {
    cv::RNG rng(1234);
    cv::Mat noise(value.size(), CV_32FC3);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sigma));
    value += noise;
  }
  cv::Mat bgr;
  value.convertTo(bgr, CV_8UC3);
  return bgr;
}

// the measurement with the image's own noise estimate, as the simulation does it
ImageAppearance Measure(const cv::Mat& bgr, const cv::Mat& ids, int id, const cv::Rect& box) {
  return ldt::sim::MeasureImageAppearance(bgr, ids, id, box, EstimateImageNoise(bgr));
}

cv::Mat Ids() {
  cv::Mat ids(kH, kW, CV_32S, cv::Scalar(0));
  ids(kPerson).setTo(cv::Scalar(7));
  return ids;
}

}  // namespace

TEST(ImageAppearance, BrightPersonOnDarkBackground) {
  const ImageAppearance a = Measure(Scene(20, 180, 1.0, 0.0), Ids(), 7, kPerson);
  ASSERT_TRUE(a.measured);
  EXPECT_NEAR(a.luminance, 180.0, 0.5);
  EXPECT_NEAR(a.background_luminance, 20.0, 0.5);
  EXPECT_NEAR(a.noise, 0.0, 0.2);
  EXPECT_NEAR(a.contrast, 160.0, 1.0);
}

TEST(ImageAppearance, DarkNoisyPersonHasLowContrastAndMeasuredNoise) {
  // the same scene with the light at 8 %, no gain: 1.6 vs 14.4 grey levels, noise sigma 1.2
  const ImageAppearance dark = Measure(Scene(20, 180, 0.08, 1.2), Ids(), 7, kPerson);
  ASSERT_TRUE(dark.measured);
  EXPECT_NEAR(dark.luminance, 14.4, 1.0);
  EXPECT_NEAR(dark.background_luminance, 1.6, 1.0);
  EXPECT_LT(dark.contrast, 15.0);
  EXPECT_GT(dark.noise, 0.3);
  // a dark person barely above a dark background, drowned in gain noise
  const ImageAppearance noisy = Measure(Scene(40, 46, 1.0, 12.0), Ids(), 7, kPerson);
  ASSERT_TRUE(noisy.measured);
  // luma noise of independent channel noise: sigma * sqrt(0.299^2 + 0.587^2 + 0.114^2) = 0.67 sigma
  EXPECT_NEAR(noisy.noise, 0.67 * 12.0, 0.2 * 0.67 * 12.0);
  EXPECT_LT(noisy.contrast, 9.0);  // the noise's share is taken out of the RMS contrast
  EXPECT_LT(noisy.contrast / noisy.noise, 1.0);
}

TEST(ImageAppearance, AutoExposureGainRestoresContrastAndTexture) {
  // the dark scene brightened by a gain of 8 shows (nearly) the contrast of the lit scene
  const ImageAppearance lit = Measure(Scene(20, 120, 1.0, 1.2, true), Ids(), 7, kPerson);
  const ImageAppearance gained =
      Measure(Scene(20 * 0.125, 120 * 0.125, 8.0, 9.6, true), Ids(), 7, kPerson);
  const ImageAppearance dark =
      Measure(Scene(20 * 0.125, 120 * 0.125, 1.0, 1.2, true), Ids(), 7, kPerson);
  EXPECT_NEAR(gained.contrast, lit.contrast, 0.1 * lit.contrast);
  EXPECT_LT(dark.contrast, 0.2 * lit.contrast);
  EXPECT_GT(gained.noise, 4 * lit.noise);
  // texture counts: half of the person at 60 instead of 120 on a background of 20 (RMS of 100, 40)
  EXPECT_NEAR(lit.contrast, std::sqrt((100.0 * 100 + 40.0 * 40) / 2), 2.0);
}

TEST(ImageAppearance, RingExcludesOnlyThePersonAndOtherPeopleCount) {
  cv::Mat bgr = Scene(20, 180, 1.0, 0.0);
  cv::Mat ids = Ids();
  // another person (id 3) of grey 100 right of the person, inside the ring
  const cv::Rect other(kPerson.x + kPerson.width, kPerson.y, 8, kPerson.height);
  bgr(other).setTo(cv::Scalar::all(100));
  ids(other).setTo(cv::Scalar(3));
  const ImageAppearance a = Measure(bgr, ids, 7, kPerson);
  EXPECT_GT(a.background_luminance, 21.0);  // the neighbour is background for person 7
  EXPECT_LT(a.background_luminance, 100.0);
  EXPECT_NEAR(a.luminance, 180.0, 0.5);
  // a person without pixels in its box is not measured
  const ImageAppearance none = Measure(bgr, ids, 9, kPerson);
  EXPECT_FALSE(none.measured);
  EXPECT_EQ(none.contrast, 0.0);
  // a box reaching out of the image is clipped
  const ImageAppearance clipped = Measure(bgr, ids, 7, cv::Rect(-20, -20, 200, 200));
  EXPECT_TRUE(clipped.measured);
  EXPECT_NEAR(clipped.luminance, 180.0, 0.5);
}

TEST(ImageAppearance, NoiseEstimateReadsGainNoiseThroughJpeg) {
  // flat grey with per-channel noise sigma s: luma noise 0.67 s; JPEG 85 keeps most of it at the
  // scale the estimate looks at
  for (double sigma : {4.0, 9.6}) {
    const cv::Mat noisy = Scene(100, 100, 1.0, sigma);
    EXPECT_NEAR(EstimateImageNoise(noisy), 0.67 * sigma, 0.1 * 0.67 * sigma) << sigma;
    std::vector<uchar> jpeg;
    cv::imencode(".jpg", noisy, jpeg, {cv::IMWRITE_JPEG_QUALITY, 85});
    EXPECT_NEAR(EstimateImageNoise(cv::imdecode(jpeg, cv::IMREAD_COLOR)), 0.67 * sigma,
                0.25 * 0.67 * sigma)
        << sigma;
  }
  // edges do not count as noise
  EXPECT_LT(EstimateImageNoise(Scene(20, 180, 1.0, 0.0, true)), 0.1);
}
