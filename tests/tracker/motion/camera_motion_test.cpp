// Camera-motion compensation: the homography's box map, and the estimator on synthetic frames
// whose motion is known (a textured scene shifted, a flat one, a large moving patch masked).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "tracker/motion/camera_motion.h"

namespace ldt::tracker {
namespace {

// a 640x480 scene with corners everywhere: random grey blobs, blurred so that Lucas-Kanade
// flow has gradients to follow
cv::Mat TexturedScene(int width = 640, int height = 480, uint64_t seed = 7) {
  cv::Mat noise(height / 8, width / 8, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat scene;
  cv::resize(noise, scene, cv::Size(width, height), 0, 0, cv::INTER_NEAREST);
  cv::GaussianBlur(scene, scene, cv::Size(5, 5), 1.5);
  return scene;
}

// `image` moved by (dx, dy) px (the borders replicated)
cv::Mat Shifted(const cv::Mat& image, double dx, double dy) {
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::Mat out;
  cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

// the estimate's motion of the image centre, px
cv::Point2d CentreMotion(const ImageMotion& m, int width = 640, int height = 480) {
  double x = 0.0, y = 0.0;
  m.MapPoint(0.5 * width, 0.5 * height, &x, &y);
  return {x - 0.5 * width, y - 0.5 * height};
}

TEST(ImageMotion, IdentityLeavesBoxesAlone) {
  const ImageMotion m;
  EXPECT_TRUE(m.IsIdentity());
  const Box b{10, 20, 30, 40};
  const Box a = m.Apply(b);
  EXPECT_EQ(a.left, 10);
  EXPECT_EQ(a.top, 20);
  EXPECT_EQ(a.width, 30);
  EXPECT_EQ(a.height, 40);
  EXPECT_DOUBLE_EQ(m.CentreShift(640, 480), 0.0);
}

TEST(ImageMotion, TranslationAndScaleMoveTheBox) {
  ImageMotion m;
  m.h = {2, 0, 5, 0, 2, -3, 0, 0, 1};  // x' = 2x + 5, y' = 2y - 3
  EXPECT_FALSE(m.IsIdentity());
  const Box a = m.Apply(Box{10, 20, 30, 40});
  EXPECT_DOUBLE_EQ(a.left, 25);
  EXPECT_DOUBLE_EQ(a.top, 37);
  EXPECT_DOUBLE_EQ(a.width, 60);
  EXPECT_DOUBLE_EQ(a.height, 80);
  EXPECT_DOUBLE_EQ(m.CentreShift(100, 100), std::hypot(55.0, 47.0));
}

// a camera turning about its vertical axis: the homography K R K^-1 moves the frame's edges
// further than its centre, and a box keeps its centre's motion
TEST(ImageMotion, RotationHomographyMapsBoxesByTheirCorners) {
  const double f = 320, cx = 320, cy = 240, t = 0.08;
  const cv::Mat k = (cv::Mat_<double>(3, 3) << f, 0, cx, 0, f, cy, 0, 0, 1);
  const cv::Mat r = (cv::Mat_<double>(3, 3) << std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t),
                     0, std::cos(t));
  cv::Mat h = k * r * k.inv();
  h /= h.at<double>(2, 2);
  ImageMotion m;
  for (int i = 0; i < 9; ++i) m.h[i] = h.at<double>(i / 3, i % 3);
  const cv::Point2d centre = CentreMotion(m);
  EXPECT_NEAR(centre.x, f * std::tan(t), 1e-9);
  EXPECT_NEAR(centre.y, 0.0, 1e-9);
  double edge_x = 0.0, edge_y = 0.0;
  m.MapPoint(0.0, cy, &edge_x, &edge_y);
  EXPECT_GT(std::abs(edge_x - 0.0), 1.4 * std::abs(centre.x));
  const Box a = m.Apply(Box{310, 200, 20, 80});  // a person at the centre
  EXPECT_NEAR(a.CenterX() - 320, centre.x, 0.5);
  EXPECT_NEAR(a.CenterY(), 240, 0.5);
  EXPECT_NEAR(a.height, 80, 1.0);
}

// the soft gate's partial map: a share of a shift and zoom moves the box that share of the way,
// an unnormalised H (h[8] != 1) blends as the same map, and a share outside [0, 1] is refused
TEST(ImageMotion, BlendScalesTheMotionTowardTheIdentity) {
  ImageMotion m;
  m.h = {2, 0, 10, 0, 2, -6, 0, 0, 2};  // x' = x + 5, y' = y - 3 (h[8] = 2)
  EXPECT_TRUE(m.Blend(0.0).IsIdentity());
  const Box full = m.Blend(1.0).Apply(Box{10, 20, 30, 40});
  EXPECT_DOUBLE_EQ(full.left, 15);
  EXPECT_DOUBLE_EQ(full.top, 17);
  const Box part = m.Blend(0.4).Apply(Box{10, 20, 30, 40});
  EXPECT_NEAR(part.left, 12, 1e-12);
  EXPECT_NEAR(part.top, 18.8, 1e-12);
  EXPECT_NEAR(part.width, 30, 1e-12);
  EXPECT_NEAR(m.Blend(0.4).CentreShift(100, 100), 0.4 * std::hypot(5.0, 3.0), 1e-12);
  ImageMotion zoom;
  zoom.h = {1.5, 0, 0, 0, 1.5, 0, 0, 0, 1};
  EXPECT_NEAR(zoom.Blend(0.5).Apply(Box{0, 0, 40, 40}).width, 50, 1e-12);
  EXPECT_THROW(m.Blend(1.5), InternalError);
  EXPECT_THROW(m.Blend(-0.1), InternalError);
}

TEST(CameraMotionEstimator, FindsAKnownShift) {
  CameraMotionEstimator e;
  const cv::Mat scene = TexturedScene();
  EXPECT_TRUE(e.Next(e.Prepare(scene)).IsIdentity());  // no previous frame yet
  const ImageMotion m = e.Next(e.Prepare(Shifted(scene, 24.0, -6.0)));
  ASSERT_FALSE(m.IsIdentity());
  const cv::Point2d c = CentreMotion(m);
  EXPECT_NEAR(c.x, 24.0, 0.5);
  EXPECT_NEAR(c.y, -6.0, 0.5);
  // and the way back, from the shifted frame it now remembers
  const cv::Point2d back = CentreMotion(e.Next(e.Prepare(scene)));
  EXPECT_NEAR(back.x, -24.0, 0.5);
  EXPECT_NEAR(back.y, 6.0, 0.5);
}

TEST(CameraMotionEstimator, GreyInputAndIdentityForAStillCamera) {
  CameraMotionEstimator e;
  cv::Mat grey;
  cv::cvtColor(TexturedScene(), grey, cv::COLOR_BGR2GRAY);
  const MotionFrame f = e.Prepare(grey);
  EXPECT_EQ(f.grey.cols, CameraMotionOptions().width);
  EXPECT_DOUBLE_EQ(f.scale, 640.0 / CameraMotionOptions().width);
  EXPECT_EQ(f.frame_width, 640);
  EXPECT_EQ(f.frame_height, 480);
  e.Next(f);
  EXPECT_LT(e.Next(e.Prepare(grey)).CentreShift(640, 480), 0.2);
}

// nothing to track (a flat wall), a new frame size, and Reset: no estimate, the identity
TEST(CameraMotionEstimator, IdentityWithoutEvidence) {
  CameraMotionEstimator e;
  const cv::Mat flat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  e.Next(e.Prepare(flat));
  EXPECT_TRUE(e.Next(e.Prepare(flat)).IsIdentity());

  const cv::Mat scene = TexturedScene();
  e.Next(e.Prepare(scene));
  EXPECT_TRUE(e.Next(e.Prepare(TexturedScene(320, 240))).IsIdentity());  // size changed

  e.Next(e.Prepare(scene));
  e.Reset();
  EXPECT_TRUE(e.Next(e.Prepare(Shifted(scene, 20.0, 0.0))).IsIdentity());
}

// a near person walking past covers most of the frame: unmasked, the estimate follows them;
// with their box masked it follows the still background
TEST(CameraMotionEstimator, MaskedBoxesLeaveAMovingPersonOut) {
  const cv::Mat background = TexturedScene(640, 480, 1);
  const cv::Mat person = TexturedScene(640, 480, 2);
  const cv::Rect before(100, 0, 420, 480), after(130, 0, 420, 480);
  cv::Mat a = background.clone(), b = background.clone();
  person(cv::Rect(100, 0, 420, 480)).copyTo(a(before));
  person(cv::Rect(100, 0, 420, 480)).copyTo(b(after));  // the person moved 30 px right
  CameraMotionEstimator unmasked, masked;
  unmasked.Next(unmasked.Prepare(a));
  masked.Next(masked.Prepare(a));
  EXPECT_NEAR(CentreMotion(unmasked.Next(unmasked.Prepare(b))).x, 30.0, 1.0);
  const std::vector<Box> boxes{Box{100, 0, 420, 480}};
  EXPECT_LT(masked.Next(masked.Prepare(b), boxes).CentreShift(640, 480), 1.0);
}

TEST(CameraMotionEstimator, RefusesWhatIsNotAnImage) {
  CameraMotionEstimator e;
  EXPECT_THROW(e.Prepare(cv::Mat()), InternalError);
  EXPECT_THROW(e.Prepare(cv::Mat(48, 64, CV_32FC1, cv::Scalar(0.5))), InternalError);
  EXPECT_THROW(e.Next(MotionFrame{}), InternalError);
  CameraMotionOptions bad;
  bad.min_matches = 2;
  EXPECT_THROW(CameraMotionEstimator{bad}, InternalError);
}

}  // namespace
}  // namespace ldt::tracker
