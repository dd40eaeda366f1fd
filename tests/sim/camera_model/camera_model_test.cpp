// Tests of the camera model: off switches pass images through, JPEG changes pixels, noise grows as
// the light falls, auto-exposure converges with its stated lag, motion blur streaks along the
// motion, seeded determinism, validation messages.
#include "sim/camera_model/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace ldt::sim {
namespace {

CameraModelConfig AllOff() {
  CameraModelConfig c;
  c.auto_exposure.enabled = false;
  c.noise.enabled = false;
  c.motion_blur.enabled = false;
  c.jpeg.enabled = false;
  return c;
}

// a textured test image: gradient plus a few shapes, scaled to mean brightness about `mean`
cv::Mat Scene(double scale) {
  cv::Mat image(120, 160, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(60 + x), static_cast<uchar>(80 + y),
                                            static_cast<uchar>(120 + ((x / 8 + y / 8) % 2) * 60));
    }
  }
  cv::rectangle(image, cv::Rect(40, 30, 30, 50), cv::Scalar(20, 20, 200), cv::FILLED);
  cv::Mat scaled;
  image.convertTo(scaled, CV_8UC3, scale);
  return scaled;
}

double MeanGrey(const cv::Mat& image) {
  const cv::Scalar m = cv::mean(image);
  return (m[0] + m[1] + m[2]) / 3;
}

// standard deviation of (output - gain * input): the noise alone
double NoiseStd(const cv::Mat& output, const cv::Mat& input, double gain) {
  cv::Mat out_f, in_f;
  output.convertTo(out_f, CV_32FC3);
  input.convertTo(in_f, CV_32FC3, gain);
  cv::Mat diff = out_f - in_f;
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  return stddev[0];
}

TEST(CameraModel, AllOffLeavesTheImageUnchanged) {
  CameraModel model(AllOff(), 0);
  const cv::Mat input = Scene(1.0);
  for (int frame = 0; frame < 3; ++frame) {
    const cv::Mat output = model.Apply(input, frame, 1.0 / 30, ImageMotion{800, 0});
    EXPECT_EQ(cv::norm(output, input, cv::NORM_INF), 0.0);
  }
  EXPECT_DOUBLE_EQ(model.Gain(), 1.0);
}

TEST(CameraModel, JpegChangesPixelsMoreAtLowQuality) {
  CameraModelConfig config = AllOff();
  config.jpeg.enabled = true;
  const cv::Mat input = Scene(1.0);
  config.jpeg.quality = 90;
  const double fine = cv::norm(CameraModel(config, 0).Apply(input, 0, 0.0, {}), input, cv::NORM_L2);
  config.jpeg.quality = 20;
  const double coarse =
      cv::norm(CameraModel(config, 0).Apply(input, 0, 0.0, {}), input, cv::NORM_L2);
  EXPECT_GT(fine, 0.0);
  EXPECT_GT(coarse, 1.5 * fine);
}

TEST(CameraModel, NoiseGrowsAsTheLightFalls) {
  CameraModelConfig config = AllOff();
  config.auto_exposure.enabled = true;
  config.noise.enabled = true;
  double previous_std = 0, previous_gain = 0;
  for (double light : {1.0, 0.5, 0.25, 0.1}) {
    SCOPED_TRACE(light);
    CameraModel model(config, 1);
    const cv::Mat input = Scene(light);
    const cv::Mat output = model.Apply(input, 0, 1.0 / 30, {});
    const double noise = NoiseStd(output, input, model.Gain());
    EXPECT_GT(model.Gain(), previous_gain);
    EXPECT_GT(noise, previous_std * 1.3);
    EXPECT_NEAR(noise, model.NoiseSigma(), 0.15 * model.NoiseSigma() + 0.3);  // rounding adds ~0.29
    // the exposure brings the mean back to its target while the gain allows
    if (model.Gain() < config.auto_exposure.max_gain) {
      EXPECT_NEAR(MeanGrey(output), config.auto_exposure.target_mean, 6.0);
    }
    previous_std = noise;
    previous_gain = model.Gain();
  }
}

TEST(CameraModel, AutoExposureConvergesWithItsLag) {
  CameraModelConfig config = AllOff();
  config.auto_exposure.enabled = true;
  config.auto_exposure.time_constant = 0.5;
  CameraModel model(config, 0);
  const double dt = 1.0 / 30;
  const cv::Mat bright = Scene(1.0), dim = Scene(0.4);
  model.Apply(bright, 0, dt, {});
  const double gain_bright = model.Gain();
  EXPECT_NEAR(gain_bright, config.auto_exposure.target_mean / MeanGrey(bright),
              1e-9);  // starts converged
  const double gain_dim = config.auto_exposure.target_mean / MeanGrey(dim);
  // after one time constant (15 frames) log(gain) has covered 1 - 1/e of the way
  for (int frame = 1; frame <= 15; ++frame) model.Apply(dim, frame, dt, {});
  const double covered = std::log(model.Gain() / gain_bright) / std::log(gain_dim / gain_bright);
  EXPECT_NEAR(covered, 1 - std::exp(-1.0), 0.01);
  for (int frame = 16; frame <= 150; ++frame) model.Apply(dim, frame, dt, {});
  EXPECT_NEAR(model.Gain(), gain_dim, 0.01 * gain_dim);
  // limits hold in the dark
  CameraModel dark(config, 0);
  dark.Apply(Scene(0.02), 0, dt, {});
  EXPECT_DOUBLE_EQ(dark.Gain(), config.auto_exposure.max_gain);
}

TEST(CameraModel, MotionBlurStreaksAlongTheMotion) {
  CameraModelConfig config = AllOff();
  config.motion_blur.enabled = true;
  config.motion_blur.exposure_time = 0.01;
  cv::Mat edge(60, 80, CV_8UC3, cv::Scalar::all(0));
  edge(cv::Rect(40, 0, 40, 60)).setTo(cv::Scalar::all(255));
  CameraModel model(config, 0);
  // 1000 px/s horizontally for 10 ms: a 10 px streak across the vertical edge
  const cv::Mat moving = model.Apply(edge, 0, 0.0, ImageMotion{1000, 0});
  int intermediate = 0;
  for (int x = 0; x < edge.cols; ++x) {
    const int v = moving.at<cv::Vec3b>(30, x)[0];
    intermediate += v > 10 && v < 245;
  }
  EXPECT_GE(intermediate, 7);
  EXPECT_LE(intermediate, 11);
  // vertical motion does not blur a vertical edge; slow motion is below the minimum streak
  EXPECT_EQ(cv::norm(model.Apply(edge, 0, 0.0, ImageMotion{0, 1000}), edge, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(model.Apply(edge, 0, 0.0, ImageMotion{50, 0}), edge, cv::NORM_INF), 0.0);
}

TEST(CameraModel, NoiseIsSeededByCameraAndFrame) {
  CameraModelConfig config = AllOff();
  config.noise.enabled = true;
  config.seed = 5;
  const cv::Mat input = Scene(0.5);
  const cv::Mat a = CameraModel(config, 0).Apply(input, 7, 0.0, {});
  const cv::Mat b = CameraModel(config, 0).Apply(input, 7, 0.0, {});
  const cv::Mat other_frame = CameraModel(config, 0).Apply(input, 8, 0.0, {});
  const cv::Mat other_camera = CameraModel(config, 1).Apply(input, 7, 0.0, {});
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, other_frame, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, other_camera, cv::NORM_INF), 0.0);
}

TEST(CameraModel, ImageMotionFromARotatingCamera) {
  const double w[3] = {0.0, 1.0, 0.0}, v[3] = {0.5, 0.0, 0.0};
  const ImageMotion pan = ImageMotionFromCameraMotion(w, v, 320.0, 320.0, 2.0);
  EXPECT_DOUBLE_EQ(pan.vx, -320.0 * (0.25 + 1.0));
  EXPECT_DOUBLE_EQ(pan.vy, 0.0);
}

TEST(CameraModelConfig, ValidateNamesTheField) {
  CameraModelConfig config;
  EXPECT_NO_THROW(config.Validate());
  config.jpeg.quality = 0;
  try {
    config.Validate();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "camera_model.jpeg.quality: must be in [1, 100], got 0");
  }
  config = CameraModelConfig{};
  config.auto_exposure.time_constant = 0;
  try {
    CameraModel model(config, 0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "camera_model.auto_exposure.time_constant: must be > 0 s, got 0");
  }
}

}  // namespace
}  // namespace ldt::sim
